// Every command takes the options it uses and refuses the others: each of orient's shared
// options is listed in a command's --help exactly when the command takes it (the table
// below, written from what each command does, not read from the code), an option it does
// not take is a usage error that says why, and the record options it takes do what they
// say (--input, --output, --output-format, --keep-going).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"

using orient::test::has;
using orient::test::Result;
using orient::test::run_orient;
using orient::test::words;

namespace {

// Each shared option, and a value when it takes one.
const std::vector<std::pair<std::string, std::string>> kShared = {
    {"--preset", "blender"},   {"--order", "zyx"},       {"--radians", ""},          {"--scalar-last", ""},
    {"--scalar-first", ""},    {"--row-vectors", ""},    {"--column-vectors", ""},   {"--column-major", ""},
    {"--row-major", ""},       {"--4x4", ""},            {"--canonical", ""},        {"--xyz-angles", ""},
    {"--frame", "FLU"},        {"--pose", ""},           {"--to-preset", "three"},   {"--to-order", "zyx"},
    {"--to-radians", ""},      {"--to-degrees", ""},     {"--to-scalar-last", ""},   {"--to-scalar-first", ""},
    {"--to-row-vectors", ""},  {"--to-column-vectors", ""}, {"--to-column-major", ""}, {"--to-row-major", ""},
    {"--to-frame", "ENU"},     {"--input", "FILE"},      {"--format", "csv"},        {"--delimiter", ","},
    {"--columns", "1-4"},      {"--output", "FILE"},     {"--output-format", "jsonl"}, {"--to-columns", "a,b,c,d"},
    {"--unbuffered", ""},      {"--precision", "3"},     {"--exact", ""},            {"--keep-going", ""},
    {"--strict", ""},          {"--continuous", ""},     {"--time-column", "1"},    {"--header", "qw,qx,qy,qz"},
    {"--headerless-output", ""}, {"--threads", "2"},     {"--block-size", "4096"},     {"--time-unit", "ms"},
};

enum Group : unsigned {
  conventions = 1, to = 2, to_frame = 4, pose = 8, records_in = 16, records_out = 32, errors = 64, continuity = 128,
  time = 256, text_out = 512, strict = 1024,
};
const std::map<std::string, unsigned> kGroupOf = {
    {"--preset", conventions},     {"--order", conventions},       {"--radians", conventions},
    {"--scalar-last", conventions}, {"--scalar-first", conventions}, {"--row-vectors", conventions},
    {"--column-vectors", conventions}, {"--column-major", conventions}, {"--row-major", conventions},
    {"--4x4", to},                 {"--canonical", to},   {"--xyz-angles", conventions},
    {"--frame", conventions},      {"--pose", pose},               {"--to-preset", to},
    {"--to-order", to},            {"--to-radians", to},           {"--to-degrees", to},
    {"--to-scalar-last", to},      {"--to-scalar-first", to},      {"--to-row-vectors", to},
    {"--to-column-vectors", to},   {"--to-column-major", to},      {"--to-row-major", to},
    {"--to-frame", to_frame},      {"--input", records_in},        {"--format", records_in},
    {"--delimiter", records_in},   {"--columns", records_in},      {"--output", records_out | text_out},
    {"--output-format", records_out}, {"--to-columns", records_out}, {"--unbuffered", records_out},
    {"--precision", records_out},  {"--exact", records_out},       {"--keep-going", errors},
    {"--strict", strict},          {"--continuous", continuity},   {"--time-column", time},        {"--time-unit", time},
    {"--header", records_in},      {"--headerless-output", records_out}, {"--threads", records_in},
    {"--block-size", records_in},
};

struct Command {
  std::string name;
  unsigned groups;
  std::string values;  // on the command line
  std::string stream;  // a CSV stream without a header (empty: reads none)
  std::string bad;     // ... with an invalid record between good ones
};

// What each command does, and so what it takes. Conversions, inverse and compose map a
// stream of rotations to rotations; rotate writes points (in a frame); check and identify
// judge answers (identify tries every convention itself); mean and align write one
// rotation of a stream; distance writes angles; random writes rotations it reads none of;
// delta writes the motion between rotations, over their times. --4x4 and --canonical say
// how rotations are written, so a command writing none refuses them; --strict judges
// quaternions and matrices read, so a command reading none (align and lookat read
// directions, random reads nothing) refuses it.
const unsigned kStream = conventions | to | to_frame | pose | records_in | records_out | errors | strict | continuity;
const std::vector<Command> kCommandsTaking = {
    {"euler2quat", kStream, "0 0 90", "0,0,90\n", "0,0,90\nx,0,0\n0,0,45\n"},
    {"convert", kStream, "1 0 0 0", "1,0,0,0\n", "1,0,0,0\n0,0,0,0\n0,0,0,1\n"},
    {"inverse", kStream, "1 0 0 0", "1,0,0,0\n", "1,0,0,0\n0,0,0,0\n0,0,0,1\n"},
    {"compose", kStream, "1 0 0 0 0 0 0 1", "1,0,0,0,0,0,0,1\n", "1,0,0,0,0,0,0,1\n0,0,0,0,1,0,0,0\n1,0,0,0,1,0,0,0\n"},
    {"rotate", conventions | to_frame | pose | records_in | records_out | errors | strict, "1 0 0 0 1 2 3", "1,0,0,0,1,2,3\n",
     "1,0,0,0,1,2,3\n0,0,0,0,1,2,3\n1,0,0,0,3,2,1\n"},
    {"interp", kStream | time, "1 0 0 0 0 0 0 1 --at 0.5", "0,1,0,0,0\n1,0,0,0,1\n", ""},
    {"check", conventions | pose | records_in | records_out | errors | strict | text_out, "1 0 0 0 1 0 0 0", "1,0,0,0,1,0,0,0\n",
     "1,0,0,0,1,0,0,0\n0,0,0,0,1,0,0,0\n1,0,0,0,0,0,0,1\n"},
    {"identify", pose | text_out, "1 0 0 0 1 0 0 0", "", ""},
    {"mean", conventions | to | to_frame | pose | records_in | records_out | errors | strict, "1 0 0 0", "1,0,0,0\n", ""},
    {"align", conventions | to | to_frame | records_in | records_out | errors, "1 0 0 0 1 0  0 1 0 -1 0 0",
     "1,0,0,0,1,0\n0,1,0,-1,0,0\n", ""},
    {"distance", conventions | records_in | records_out | errors | strict, "1 0 0 0 1 0 0 0", "1,0,0,0,1,0,0,0\n",
     "1,0,0,0,1,0,0,0\n0,0,0,0,1,0,0,0\n1,0,0,0,0,0,0,1\n"},
    {"random", conventions | to | to_frame | records_out, "", "", ""},
    {"lookat", conventions | to | to_frame | records_in | records_out | errors | continuity, "0 1 0", "0,1,0\n",
     "0,1,0\nx,0,0\n1,0,0\n"},
    {"delta", conventions | to | to_frame | pose | records_in | records_out | errors | strict | time, "1 0 0 0 0 0 0 1",
     "1,0,0,0\n0,0,0,1\n", "1,0,0,0\n0,0,0,1\n0,0,0,0\n1,0,0,0\n"},
};

bool lists(const std::string& help, const std::string& flag) {
  for (std::size_t at = help.find(flag); at != std::string::npos; at = help.find(flag, at + 1)) {
    const std::size_t end = at + flag.size();
    const bool starts = at == 0 || help[at - 1] == ' ' || help[at - 1] == ',';
    const bool ends = end == help.size() || help[end] == ' ' || help[end] == '\n';
    if (starts && ends) return true;
  }
  return false;
}

std::string temp_file(const std::string& name, const std::string& content) {
  const std::string path = std::string(std::getenv("TMPDIR") != nullptr ? std::getenv("TMPDIR") : "/tmp") +
                           "/orient-options-" + name;
  std::ofstream(path) << content;
  return path;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("options: each command lists exactly the shared options of what it does, and refuses the others") {
  for (const Command& c : kCommandsTaking) {
    const Result help = run_orient({c.name, "--help"});
    REQUIRE(help.status == 0);
    for (const auto& [flag, value] : kShared) {
      INFO(c.name << " " << flag);
      const bool takes = (c.groups & kGroupOf.at(flag)) != 0;
      CHECK(lists(help.out, flag) == takes);
      if (takes) continue;
      std::vector<std::string> args = {c.name, flag};
      if (!value.empty()) args.push_back(value);
      for (const std::string& w : words(c.values)) args.push_back(w);
      const Result r = run_orient(args, c.stream);
      CHECK(r.status == 2);
      CHECK(has(r.err, "orient: " + c.name + " does not take " + flag + ": "));
    }
  }
}

TEST_CASE("options: --input reads the file as standard input is read, --output writes what standard output gets") {
  for (const Command& c : kCommandsTaking) {
    INFO(c.name);
    std::vector<std::string> base = {c.name};  // a stream, or the values on the command line
    if (c.name == "interp") base = {"interp", "--at", "0.5"};
    if (c.name == "random") base = {"random", "--count", "3", "--seed", "2"};
    std::vector<std::string> values;
    if (c.stream.empty()) values = words(c.values);
    auto run = [&](std::vector<std::string> extra) {
      std::vector<std::string> args = base;
      args.insert(args.end(), extra.begin(), extra.end());
      args.insert(args.end(), values.begin(), values.end());
      return run_orient(args, c.stream);
    };
    const Result plain = run({});
    REQUIRE(plain.status == 0);
    REQUIRE(!plain.out.empty());
    if ((c.groups & records_in) != 0) {
      std::vector<std::string> args = base;
      args.insert(args.end(), {"--input", temp_file(c.name + ".in", c.stream)});
      CHECK(run_orient(args).out == plain.out);
    }
    if ((c.groups & (records_out | text_out)) != 0) {
      const std::string out = temp_file(c.name + ".out", "");
      const Result r = run({"--output", out});
      CHECK(r.status == 0);
      CHECK(r.out.empty());
      CHECK(read_file(out) == plain.out);
      std::remove(out.c_str());
    }
    if ((c.groups & records_out) != 0) {
      const Result r = run({"--output-format", "jsonl"});
      CHECK(r.out != plain.out);
      CHECK((r.out.rfind('[', 0) == 0 || r.out.rfind('{', 0) == 0));
    }
  }
}

TEST_CASE("options: --keep-going goes past an invalid record, still exiting 3") {
  for (const Command& c : kCommandsTaking) {
    if (c.bad.empty()) continue;
    INFO(c.name);
    const Result stop = run_orient({c.name}, c.bad), go = run_orient({c.name, "--keep-going"}, c.bad);
    CHECK(stop.status == 3);
    CHECK(go.status == 3);
    CHECK(std::count(go.out.begin(), go.out.end(), '\n') == std::count(stop.out.begin(), stop.out.end(), '\n') + 1);
  }
}

TEST_CASE("options: explain and identify take no --input, explain writes its steps and output to --output") {
  CHECK(has(run_orient(words("identify --input x 1 0 0 0 1 0 0 0")).err, "identify does not take --input"));
  const Result e = run_orient(words("explain euler2quat --input x"));
  CHECK(e.status == 2);
  CHECK(has(e.err, "explain shows the steps for values given on the command line"));
  const std::string out = temp_file("explain.out", "");
  const Result r = run_orient({"explain", "euler2quat", "--output", out, "0", "0", "90"});
  CHECK(r.status == 0);
  CHECK(r.out.empty());
  CHECK(read_file(out) == run_orient(words("explain euler2quat 0 0 90")).out);
  std::remove(out.c_str());
  CHECK(has(run_orient(words("explain mean 1 0 0 0")).err, "explain does not take mean"));
}

TEST_CASE("options: a stream's options with values on the command line are refused, not ignored") {
  // The values given are the record: nothing is read, so an option saying how to read a
  // stream would be silently dropped.
  for (const std::vector<std::string>& option : {std::vector<std::string>{"--input", "/dev/null"}, {"--format", "csv"},
                                                {"--delimiter", ";"}, {"--header", "alpha,beta,gamma"},
                                                {"--columns", "1-3"}, {"--threads", "2"}, {"--block-size", "4096"}}) {
    std::vector<std::string> args = {"euler2quat"};
    args.insert(args.end(), option.begin(), option.end());
    args.insert(args.end(), {"0", "0", "90"});
    const Result r = run_orient(args);
    INFO(option[0]);
    CHECK(r.status == 2);
    CHECK(has(r.err, option[0] + " is for records read from a stream, but the values are given on the command line"));
    CHECK(r.out.empty());
  }
  CHECK(run_orient(words("euler2quat --threads 1 0 0 90")).status == 0);  // (the default, said)
}
