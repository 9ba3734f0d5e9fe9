// Tests that walk the tables, so that a new row is tested without editing a test: every
// representation written (core's table) under every preset (core's table), as a rotation
// and as a pose, 3x3 and --4x4, in every output format (io's table). A CSV header names
// each value of its row once; JSON, JSON Lines and text write as many numbers as the CSV
// row holds; and that count is what the table says the representation writes.
#include <catch2/catch.hpp>

#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/preset.hpp"
#include "core/representation.hpp"
#include "io/format.hpp"
#include "io/number.hpp"
#include "support/process.hpp"

using orient::test::Result;
using orient::test::run_orient;

namespace {

std::vector<std::string> split(const std::string& line, char at) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string field; std::getline(s, field, at);) out.push_back(field);
  return out;
}

std::string first_line(const std::string& text, std::size_t n) {
  std::stringstream s(text);
  std::string line;
  for (std::size_t k = 0; k <= n && std::getline(s, line); ++k) {
  }
  return line;
}

// The numbers of a JSON value, however nested (a pose's members, --to all's parts).
std::size_t json_numbers(const nlohmann::json& j) {
  if (j.is_number()) return 1;
  std::size_t n = 0;
  if (j.is_structured()) {
    for (const auto& item : j) n += json_numbers(item);
  }
  return n;
}

// The numbers written in `format`: JSON Lines a value a line, a JSON document, or text.
std::size_t numbers_in(std::string_view format, const std::string& out) {
  if (format == "text") {  // (--to all's lines are labelled: "quaternion (w x y z): 1 0 0 0")
    std::size_t n = 0;
    std::stringstream s(out);
    for (std::string word; s >> word;) if (orient::io::parse_number(word)) ++n;
    return n;
  }
  if (format == "json") return json_numbers(nlohmann::json::parse(out));
  std::size_t n = 0;
  std::stringstream s(out);
  for (std::string line; std::getline(s, line);) n += json_numbers(nlohmann::json::parse(line));
  return n;
}

}  // namespace

TEST_CASE("tables: every representation x preset x pose x 4x4 writes a header of as many names as values") {
  std::vector<std::string> preset_names = {""};
  for (const orient::Preset& p : orient::presets()) preset_names.emplace_back(p.name);
  for (const orient::RepInfo& rep : orient::reps()) {
    for (const std::string& preset : preset_names) {
      for (int flags = 0; flags < 4; ++flags) {
        const bool pose = (flags & 1) != 0, homogeneous = (flags & 2) != 0;
        std::vector<std::string> args = {"convert", "--from", "quat", "--to", std::string(rep.name)};
        if (!preset.empty()) args.insert(args.end(), {"--preset", preset});
        if (pose) args.push_back("--pose");
        if (homogeneous) args.push_back("--4x4");
        orient::Convention conv;
        if (!preset.empty()) orient::apply_preset(*orient::find_preset(preset), conv);
        conv.pose = pose;
        conv.homogeneous = homogeneous;
        // A quarter turn about x, as a CSV stream with a header (named fields are read by
        // name, whatever the preset's order).
        const std::string input = pose ? "tx,ty,tz,w,x,y,z\n1,2,3,0.7071067811865476,0.7071067811865476,0,0\n"
                                       : "w,x,y,z\n0.7071067811865476,0.7071067811865476,0,0\n";
        INFO(rep.name << " --preset '" << preset << "' pose " << pose << " 4x4 " << homogeneous);

        std::vector<std::string> csv_args = args;
        csv_args.insert(csv_args.begin() + 1, {"--output-format", "csv"});
        const Result csv = run_orient(csv_args, input);
        REQUIRE(csv.status == 0);
        const std::vector<std::string> header = split(first_line(csv.out, 0), ',');
        const std::vector<std::string> row = split(first_line(csv.out, 1), ',');
        const std::size_t expected = orient::output_count(rep.rep, conv);
        CHECK(row.size() == expected);
        CHECK(header.size() == row.size());
        CHECK(std::set<std::string>(header.begin(), header.end()).size() == header.size());  // each once

        for (const std::string_view format : orient::io::format_names()) {
          if (format == "csv") continue;
          std::vector<std::string> f_args = args;
          f_args.insert(f_args.begin() + 1, {"--output-format", std::string(format)});
          const Result r = run_orient(f_args, input);
          INFO("--output-format " << format << ": " << r.out);
          REQUIRE(r.status == 0);
          CHECK(numbers_in(format, r.out) == expected);
        }
      }
    }
  }
}
