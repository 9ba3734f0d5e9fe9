// The cases of issue 8 that need files, pipes or a full disk, through the binary (the
// stream cases are golden cases in tests/golden/bad-*).
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "cli/errors.hpp"
#include "support/process.hpp"

using orient::test::numbers;
using orient::test::has;
using orient::test::run_orient;
using orient::test::run_shell;
using orient::test::words;

namespace {

// A scratch directory with one file of poses, removed at the end of the test.
struct Scratch {
  std::string dir;
  std::string file;
  static constexpr const char* kPoses = "1,0,0,0\n0,0,0,1\n";
  Scratch() {
    char t[] = "/tmp/orient-hardening-XXXXXX";
    if (mkdtemp(t) == nullptr) throw std::runtime_error("mkdtemp failed");
    dir = t;
    file = dir + "/poses.csv";
    std::ofstream(file) << kPoses;
  }
  ~Scratch() { std::system(("rm -rf '" + dir + "'").c_str()); }
  std::string read(const std::string& path) const {
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
};

}  // namespace

TEST_CASE("hardening: --output naming the --input file is refused (2) and the file is untouched") {
  Scratch s;
  const auto r = run_orient({"quat2mat", "--input", s.file, "--output", s.file});
  CHECK(r.status == 2);
  CHECK(has(r.err, "is the input file"));
  CHECK(s.read(s.file) == Scratch::kPoses);
}

TEST_CASE("hardening: the output is the input through a link or redirections: refused (2)") {
  Scratch s;
  const std::string link = s.dir + "/link.csv", hard = s.dir + "/hard.csv";
  REQUIRE(symlink(s.file.c_str(), link.c_str()) == 0);
  REQUIRE(::link(s.file.c_str(), hard.c_str()) == 0);
  CHECK(run_orient({"quat2mat", "--input", s.file, "--output", link}).status == 2);
  CHECK(run_orient({"quat2mat", "--input", link, "--output", hard}).status == 2);
  const auto in = run_shell("\"$ORIENT\" quat2mat --output '" + hard + "' < '" + s.file + "'");
  CHECK(in.status == 2);
  CHECK(has(in.err, "--output " + hard + " is the input file (stdin)"));
  CHECK(s.read(s.file) == Scratch::kPoses);
  // `< F >> F` (the shell truncates for `> F` before orient starts; appending does not).
  const auto out = run_shell("\"$ORIENT\" quat2mat < '" + s.file + "' >> '" + s.file + "'");
  CHECK(out.status == 2);
  CHECK(has(out.err, "standard output is the input file"));
  CHECK(s.read(s.file) == Scratch::kPoses);
  // Another file, and values on the command line (no input read), are fine.
  CHECK(run_orient({"quat2mat", "--input", s.file, "--output", s.dir + "/out.csv"}).status == 0);
  CHECK(run_orient({"quat2mat", "--output", s.file, "1", "0", "0", "0"}).status == 0);
}

TEST_CASE("hardening: a consumer that stops reading is not a failure: orient exits 0 quietly") {
  // orient's own status, as `set -o pipefail` sees it.
  const auto r = run_shell(
      "i=0; while [ $i -lt 30000 ]; do echo '10 20 30'; i=$((i+1)); done > big.txt; "
      "( \"$ORIENT\" euler2quat < big.txt; echo \"orient=$?\" >&2 ) | head -1; rm -f big.txt");
  CHECK(has(r.err, "orient=0"));
  CHECK(!has(r.err, "orient:"));
  CHECK(r.out == run_orient(words("euler2quat 10 20 30")).out);
}

TEST_CASE("hardening: invalid input with the output on a full disk reports both (4)") {
  const auto r = run_shell("printf '1 0 0 0\\nx 0 0 0\\n' | \"$ORIENT\" quat2mat > /dev/full");
  CHECK(r.status == 4);
  CHECK(has(r.err, "stdin:2:1: not a number: \"x\""));
  CHECK(has(r.err, "cannot write output"));
}

TEST_CASE("hardening: components beyond 1e154 or below 1e-154 keep their direction") {
  // 180 degrees about x at any scale: diag(1, -1, -1), and (180, 0, 0) as Euler angles.
  for (const char* x : {"1e200", "1e-200", "1e300", "4e-320"}) {
    const auto m = run_orient({"quat2mat", "0", x, "0", "0"});
    CHECK(m.status == 0);
    CHECK(numbers(m.out) == std::vector<double>{1, 0, 0, 0, -1, 0, 0, 0, -1});
    CHECK(run_orient({"quat2euler", "0", x, "0", "0"}).out == "180 0 0\n");
    CHECK(run_orient({"quat2mat", "--output-format", "jsonl", "0", x, "0", "0"}).out ==
          "[1,0,0,0,-1,0,0,0,-1]\n");
  }
  // compose: i j = k, whatever the scale of each factor.
  CHECK(run_orient(words("compose 0 1e200 0 0  0 0 1e-200 0")).out == "0 0 0 1\n");
  // interp halfway from the identity to 180 degrees about z: 90 degrees about z.
  const auto h = run_orient(words("interp --to euler 1e200 0 0 0  0 0 0 1e-300 --at 0.5"));
  CHECK(h.out == "0.5 0 0 90\n");
  // a rotation vector and an axis of any length.
  CHECK(run_orient(words("convert --from axis --to euler 0 0 1e-310 90")).out == "0 0 90\n");
  CHECK(run_orient(words("convert --from axis --to euler 0 0 1e300 90")).out == "0 0 90\n");
  // Only the all-zero quaternion is zero.
  CHECK(run_orient(words("quat2mat 0 0 0 0")).status == 3);
}

TEST_CASE("hardening: 1e-400 is zero as every strtod reads it, and -1e400 too large for a double") {
  CHECK(run_orient(words("quat2euler 1e-400 1 0 0")).out == "180 0 0\n");
  const auto r = run_orient(words("quat2mat -1e400 0 0 0"));
  CHECK(r.status == 3);
  CHECK(has(r.err, "value 1: too large for a double: \"-1e400\""));
  CHECK(has(run_orient(words("quat2mat inf 0 0 0")).err, "value 1: not a finite number: inf"));  // (the word)
}

TEST_CASE("hardening: an exception nothing else maps still gives a message and status 5") {
  std::string message;
  CHECK(orient::cli::unexpected_failure(std::make_exception_ptr(std::logic_error("boom")), message) == 5);
  CHECK(message == "internal error: boom (a bug: please report it)");
  CHECK(orient::cli::unexpected_failure(std::make_exception_ptr(std::bad_alloc()), message) == 5);
  CHECK(message == "out of memory");
  CHECK(orient::cli::unexpected_failure(std::make_exception_ptr(42), message) == 5);
  CHECK(has(message, "unknown exception"));
}
