// Every error path of the binary and its exit status (SPEC.md, "Bad input"): 2 usage,
// 3 invalid input, 4 I/O; messages name where and what.
#include <catch2/catch.hpp>

#include "support/process.hpp"

using orient::test::has;
using orient::test::run_orient;
using orient::test::run_shell;
using orient::test::words;

TEST_CASE("errors: an unknown option is a usage error (2) with a hint") {
  const auto r = run_orient(words("euler2quat --bogus 1 2 3"));
  CHECK(r.status == 2);
  CHECK(has(r.err, "unknown option --bogus"));
  CHECK(has(r.err, "Try 'orient euler2quat --help'"));
  CHECK(r.out.empty());
}

TEST_CASE("errors: an unknown command, or none, is a usage error (2)") {
  const auto r = run_orient({"eulr2quat", "1", "2", "3"});
  CHECK(r.status == 2);
  CHECK(has(r.err, "unknown command 'eulr2quat'"));
  CHECK(run_orient({}).status == 2);
}

TEST_CASE("errors: a wrong number of values on the command line is a usage error (2)") {
  const auto r = run_orient(words("euler2quat 1 2"));
  CHECK(r.status == 2);
  CHECK(has(r.err, "expected 3 angles in degrees (xyz), found 2 values"));
  CHECK(run_orient(words("quat2mat 1 0 0")).status == 2);
  CHECK(run_orient(words("mat2quat 1 0 0 0 1 0 0 0 1 0")).status == 2);
  CHECK(run_orient(words("compose 1 0 0 0")).status == 2);
  CHECK(run_orient(words("rotate 1 0 0 0 1 0")).status == 2);
}

TEST_CASE("errors: a bad --order, --from or --precision is a usage error (2)") {
  const auto r = run_orient(words("euler2quat --order xYz 1 2 3"));
  CHECK(r.status == 2);
  CHECK(has(r.err, "--order xYz"));
  CHECK(run_orient(words("euler2quat --order xxy 1 2 3")).status == 2);
  CHECK(run_orient(words("convert --from matrix 1 0 0 0")).status == 2);
  CHECK(run_orient(words("euler2quat --precision 99 1 2 3")).status == 2);
  CHECK(run_orient(words("compose --left 1,x,0,0 1 0 0 0")).status == 2);
}

TEST_CASE("errors: a non-number on the command line is invalid input (3), named by position") {
  const auto r = run_orient(words("euler2quat 1 abc 3"));
  CHECK(r.status == 3);
  CHECK(has(r.err, "orient: command line: value 2: not a number: \"abc\""));
}

TEST_CASE("errors: NaN and infinity are invalid input (3)") {
  const auto n = run_orient(words("euler2quat 1 nan 3"));
  CHECK(n.status == 3);
  CHECK(has(n.err, "value 2: not a finite number"));
  CHECK(run_orient(words("quat2mat 1 0 0 -inf")).status == 3);
  CHECK(run_orient(words("rotate 1 0 0 0  0 inf 0")).status == 3);
}

TEST_CASE("errors: a zero quaternion is invalid input (3), never a NaN") {
  const auto r = run_orient(words("quat2mat 0 0 0 0"));
  CHECK(r.status == 3);
  CHECK(has(r.err, "zero quaternion"));
  CHECK(r.out.empty());
}

TEST_CASE("errors: a reflection or a matrix far from orthogonal is invalid input (3)") {
  const auto r = run_orient(words("mat2quat 1 0 0 0 1 0 0 0 -1"));
  CHECK(r.status == 3);
  CHECK(has(r.err, "reflection"));
  const auto s = run_orient(words("mat2quat 2 0 0 0 2 0 0 0 2"));
  CHECK(s.status == 3);
  CHECK(has(s.err, "far from orthogonal"));
  const auto t = run_orient(words("mat2quat 1 0 0 7  0 1 0 0  0 0 1 0  0 0 0 1"));
  CHECK(t.status == 3);
  CHECK(has(t.err, "value 4: 4x4 matrix is not a pure rotation: m14 is 7"));
}

TEST_CASE("errors: a zero axis with a non-zero angle is invalid input (3)") {
  CHECK(run_orient(words("axis2quat 0 0 0 30")).status == 3);
  CHECK(run_orient(words("axis2quat 0 0 0 0")).out == "1 0 0 0\n");
}

TEST_CASE("errors: in a stream, every earlier record is written, then SOURCE:LINE:COLUMN, status 3") {
  const auto r = run_orient({"euler2quat"}, "0 0 0\n0 0 180\n0 zz 0\n90 0 0\n");
  CHECK(r.status == 3);
  CHECK(r.out == "1 0 0 0\n0 0 0 1\n");
  CHECK(has(r.err, "orient: stdin:3:3: not a number: \"zz\""));
}

TEST_CASE("errors: in a stream, a wrong value count and a bad value name their line") {
  const auto r = run_orient({"quat2mat"}, "1 0 0 0\n1 0 0\n");
  CHECK(r.status == 3);
  CHECK(has(r.err, "stdin:2:1: expected 4 values (w x y z), found 3 values"));
  const auto z = run_orient({"quat2mat"}, "1 0 0 0\n0  0 0 0\n");
  CHECK(has(z.err, "stdin:2:1: zero quaternion"));
  const auto n = run_orient({"quat2mat"}, "1 0 nan 0\n");
  CHECK(has(n.err, "stdin:1:5: not a finite number"));
}

TEST_CASE("errors: --keep-going reports each invalid record, skips it, and still exits 3") {
  const auto r = run_orient({"euler2quat", "--keep-going"}, "0 0 0\nx 0 0\n0 0 180\n1 2\n0 0 0\n");
  CHECK(r.status == 3);
  CHECK(r.out == "1 0 0 0\n0 0 0 1\n1 0 0 0\n");
  CHECK(has(r.err, "stdin:2:1: not a number"));
  CHECK(has(r.err, "stdin:4:1: expected 3 angles"));
}

TEST_CASE("errors: a non-unit quaternion is normalised with a warning, --strict rejects it") {
  const auto r = run_orient(words("quat2mat 0 0 0 2"));
  CHECK(r.status == 0);
  CHECK(has(r.err, "warning: command line: quaternion normalised: its norm was 2"));
  CHECK(r.out == "-1 0 0 0 -1 0 0 0 1\n");
  const auto s = run_orient(words("quat2mat --strict 0 0 0 2"));
  CHECK(s.status == 3);
  CHECK(has(s.err, "(--strict)"));
  // Rounding alone (to 4 decimals) is accepted silently, even under --strict.
  const auto q = run_orient(words("quat2mat --strict 0.7071 0 0 0.7071"));
  CHECK(q.status == 0);
  CHECK(q.err.empty());
}

TEST_CASE("errors: warnings name the first few records, then a count, never a flood") {
  std::string input;
  for (int n = 0; n < 50; ++n) input += "0 0 0 2\n";
  const auto r = run_orient({"quat2euler"}, input);
  CHECK(r.status == 0);
  CHECK(has(r.err, "stdin:5:1: quaternion normalised"));
  CHECK(!has(r.err, "stdin:6:"));
  CHECK(has(r.err, "45 more warnings not shown"));
}

TEST_CASE("errors: an unreadable --input or unwritable --output is an I/O failure (4)") {
  const auto r = run_orient(words("euler2quat --input /nonexistent/poses.txt"));
  CHECK(r.status == 4);
  CHECK(has(r.err, "cannot open /nonexistent/poses.txt"));
  CHECK(run_orient(words("euler2quat --output /nonexistent/x 1 2 3")).status == 4);
}

TEST_CASE("errors: a closed pipe ends quietly (orient ... | head -1)") {
  const auto r = run_shell(
      "i=0; while [ $i -lt 20000 ]; do echo '10 20 30'; i=$((i+1)); done | "
      "\"$ORIENT\" euler2quat | head -1");
  CHECK(r.status == 0);
  CHECK(r.out == run_orient(words("euler2quat 10 20 30")).out);  // the first record, whole
  CHECK(r.err.empty());
}

TEST_CASE("errors: other tools' words point to orient's, a file given as a value to --input") {
  const auto rpy = run_orient(words("quat2rpy 0 0 0 1"));
  CHECK(rpy.status == 2);
  CHECK(has(rpy.err, "orient's word for it is quat2euler --preset ros"));
  const auto rate = run_orient(words("interp --rate 30"), "");
  CHECK(rate.status == 2);
  CHECK(has(rate.err, "orient's word for it is --fps"));
  // Only where orient's word is taken: convert has no --fps.
  CHECK_FALSE(has(run_orient(words("convert --hz 30"), "").err, "--fps"));
  const auto file = run_orient(words("quat2euler data/poses.csv"));
  CHECK(file.status == 3);
  CHECK(has(file.err, "give it as --input data/poses.csv"));
}
