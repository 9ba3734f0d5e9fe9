// explain runs the command it explains: for every preset (as the input's and as the
// output's), every pair of them in both directions, and each family of convention flags,
// its last line is the command's own output, and the representation's own values it shows
// (before the output's listing) are the command's numbers to the 6 decimals shown.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "core/preset.hpp"
#include "support/process.hpp"

using orient::test::numbers;
using orient::test::Result;
using orient::test::run_orient;
using orient::test::words;

namespace {

// Every preset of core's table (a new row is explained without editing this test).
const std::vector<std::string> kPresets = [] {
  std::vector<std::string> names;
  for (const orient::Preset& p : orient::presets()) names.emplace_back(p.name);
  return names;
}();
const std::vector<std::string> kConversions = {"euler2quat", "quat2euler", "euler2mat", "mat2euler", "quat2mat",
                                               "mat2quat",   "euler2axis", "axis2euler", "rotvec2euler", "mat2rotvec"};
// Each family of convention flags (both sides, then the output's alone).
const std::vector<std::string> kFlags = {
    "",
    "--order zxy --xyz-angles",
    "--order ZYX",
    "--order zyz",
    "--scalar-last",
    "--to-scalar-last",
    "--row-vectors",
    "--column-major",
    "--4x4",
    "--to-row-vectors --to-column-major",
    "--radians",
    "--to-radians",
    "--to-order YXZ",
    "--frame FLU",
    "--frame RDF --to-frame ENU",
    "--canonical",
    "--pose",
    "--pose --row-vectors --frame NED",
};

std::string last_line(const std::string& text) {
  const std::size_t end = text.size() - 1;  // (text ends with a newline)
  const std::size_t start = text.rfind('\n', end - 1);
  return text.substr(start == std::string::npos ? 0 : start + 1);
}

// The input: R(30, 45, 60) as `from` under the input's conventions of `flags`, as orient
// writes it (any valid rotation serves; the test compares explain with the command).
std::string input(const std::string& from, const std::string& flags, const std::string& degrees = " 30 45 60") {
  const bool pose = flags.find("--pose") != std::string::npos;
  std::string conv = flags;  // the input side's flags only: --to- flags and --to-frame dropped
  std::string kept;
  const std::vector<std::string> w = words(conv);
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (w[k].rfind("--to-", 0) == 0) {
      if (w[k] == "--to-order" || w[k] == "--to-frame" || w[k] == "--to-preset") ++k;
      continue;
    }
    kept += " " + w[k];
  }
  const std::string angles = flags.find("--radians") != std::string::npos ? " 0.5 0.7 0.9" : degrees;
  const Result r = run_orient(words("convert --exact --from euler --to " + from + kept + (pose ? " 1 2 3" : "") + angles));
  REQUIRE(r.status == 0);
  return r.out.substr(0, r.out.size() - 1);
}

void compare(const std::string& command, const std::string& flags, const std::string& values) {
  const std::string args = command + " " + flags + " " + values;
  INFO("orient explain " << args);
  const Result e = run_orient(words("explain " + args)), c = run_orient(words(args));
  REQUIRE(c.status == 0);
  REQUIRE(e.status == 0);
  CHECK(e.err == c.err);
  CHECK(last_line(e.out) == c.out);
  // The output's own values (the line "quat = ..." before any listing) are the command's
  // when nothing lists them otherwise.
  const std::string to = command.substr(command.find('2') + 1);
  const bool listed = flags.find("scalar-last") != std::string::npos || flags.find("-vectors") != std::string::npos ||
                      flags.find("major") != std::string::npos || flags.find("4x4") != std::string::npos ||
                      flags.find("xyz-angles") != std::string::npos || flags.find("canonical") != std::string::npos ||
                      flags.find("--pose") != std::string::npos || flags.find("preset") != std::string::npos;
  if (listed || command.find('2') == std::string::npos) return;
  const std::size_t at = e.out.rfind("\n" + to + " = ");
  REQUIRE(at != std::string::npos);
  const std::vector<double> shown = numbers(e.out.substr(at + to.size() + 4, e.out.find('\n', at + 1) - at - to.size() - 4));
  const std::vector<double> written = numbers(c.out);
  REQUIRE(shown.size() == written.size());
  for (std::size_t k = 0; k < shown.size(); ++k) CHECK(std::abs(shown[k] - written[k]) <= 5e-7);
}

}  // namespace

TEST_CASE("explain: every preset, as the input's and as the output's, ends with the command's output") {
  for (const std::string& p : kPresets) {
    for (const std::string& command : kConversions) {
      const std::string from = command.substr(0, command.find('2'));
      compare(command, "--preset " + p, input(from, "--preset " + p));
      compare(command, "--to-preset " + p, input(from, ""));
    }
  }
}

TEST_CASE("explain: every pair of presets, both directions, ends with the command's output") {
  for (const std::string& a : kPresets) {
    for (const std::string& b : kPresets) {
      if (a == b) continue;
      compare("quat2euler", "--preset " + a + " --to-preset " + b, input("quat", "--preset " + a));
      compare("euler2mat", "--preset " + a + " --to-preset " + b, input("euler", "--preset " + a));
    }
  }
}

TEST_CASE("explain: each family of convention flags shows the command's numbers and ends with its output") {
  for (const std::string& flags : kFlags) {
    for (const std::string& command : kConversions) {
      if (flags.find("xyz-angles") != std::string::npos && command.find("euler") == std::string::npos) continue;
      const std::string from = command.substr(0, command.find('2'));
      compare(command, flags, input(from, flags));
    }
  }
}

TEST_CASE("explain: inverse, compose, rotate and interp end with the command's output under presets and frames") {
  for (const std::string& flags : {std::string(""), std::string("--preset unity"), std::string("--frame FLU --to-frame RUF"),
                                   std::string("--pose --preset ros")}) {
    const bool pose = flags.find("--pose") != std::string::npos;
    const std::string q = input("quat", flags);
    compare("inverse", flags, q);
    compare("compose", flags, q + " " + q);
    if (!pose || flags.find("ros") != std::string::npos) compare("rotate", flags, q + " 1 2 3");
    compare("interp", flags + " --at 0.25", q + " " + input("quat", flags, " -20 10 120"));
  }
}
