// The lecture's examples again, through the orient binary as a student would type them.
#include <catch2/catch.hpp>

#include "support/process.hpp"

using orient::test::numbers;
using orient::test::run_orient;
using orient::test::words;

namespace {
void check_numbers(const std::string& command, const std::vector<double>& expected, double tol) {
  const auto r = run_orient(words(command));
  INFO("orient " << command << "\nstdout: " << r.out << "stderr: " << r.err);
  REQUIRE(r.status == 0);
  const std::vector<double> got = numbers(r.out);
  REQUIRE(got.size() == expected.size());
  for (std::size_t n = 0; n < got.size(); ++n) CHECK(got[n] == Approx(expected[n]).margin(tol));
}
constexpr double kExact = 1e-15;
}  // namespace

TEST_CASE("lecture via orient, Quaternions: compose i j = k and i i = -1, signs kept") {
  check_numbers("compose 0 1 0 0  0 0 1 0", {0, 0, 0, 1}, 0);
  check_numbers("compose 0 1 0 0  0 1 0 0", {-1, 0, 0, 0}, 0);
  check_numbers("compose 0 0 1 0  0 1 0 0", {0, 0, 0, -1}, 0);
}

TEST_CASE("lecture via orient, Euler Angles: euler2quat 45 45 45") {
  check_numbers("euler2quat 45 45 45",
                {0.8446231986207332, 0.1913417161825449, 0.46193976625564337, 0.1913417161825449},
                kExact);
}

TEST_CASE("lecture via orient, Euler Angles: euler2mat 45 45 45 acts on column vectors") {
  check_numbers("euler2mat 45 45 45",
                {0.5, -0.146446609406726, 0.853553390593274, 0.5, 0.853553390593274,
                 -0.146446609406726, -0.707106781186548, 0.5, 0.5},
                1e-14);
}

TEST_CASE("lecture via orient, Euler Angles: the printed 4x4 is euler2mat --row-vectors --4x4") {
  check_numbers("euler2mat --row-vectors --4x4 45 45 45",
                {0.5, 0.5, -0.707106781186548, 0, -0.146446609406726, 0.853553390593274, 0.5, 0,
                 0.853553390593274, -0.146446609406726, 0.5, 0, 0, 0, 0, 1},
                1e-14);
}

TEST_CASE("lecture via orient, airplane: glRotatef x y z by 45 is --order XYZ") {
  check_numbers("euler2quat --order XYZ 45 45 45",
                {0.7325378163287418, 0.46193976625564337, 0.1913417161825449, 0.46193976625564337},
                kExact);
  check_numbers("euler2mat --order XYZ 45 45 45",
                {0.5, -0.5, 0.707106781186548, 0.853553390593274, 0.146446609406726, -0.5,
                 0.146446609406726, 0.853553390593274, 0.5},
                1e-14);
}

TEST_CASE("lecture via orient, airplane printout: the printed quaternion, pasted with commas") {
  // Norm 0.993: normalised with a warning; its matrix is the formula's rows (LECTURE.md).
  const auto r = run_orient(words("quat2mat --scalar-last -0.46, -0.21, -0.41, 0.75"));
  REQUIRE(r.status == 0);
  CHECK(r.err.find("warning: command line: quaternion normalised") != std::string::npos);
  const std::vector<double> expected = {0.5697, 0.8194, 0.0631, -0.4277, 0.2301,
                                        0.8742, 0.7018, -0.525, 0.4815};
  const std::vector<double> got = numbers(r.out);
  REQUIRE(got.size() == 9);
  for (std::size_t n = 0; n < 9; ++n) CHECK(got[n] == Approx(expected[n]).margin(1e-4));
}

TEST_CASE("lecture via orient, airplane printout: the printed matrix gives the printed quaternion") {
  // Two-decimal entries: projected to the nearest rotation, within 0.01 of the print.
  const auto r =
      run_orient(words("mat2quat --scalar-last --canonical 0.55 0.82 0.06 -0.43 0.22 0.87 0.71 -0.51 0.48"));
  REQUIRE(r.status == 0);
  CHECK(r.err.find("nearest rotation") != std::string::npos);
  const std::vector<double> got = numbers(r.out);
  const std::vector<double> expected = {-0.4612, -0.2161, -0.4194, 0.7515};
  REQUIRE(got.size() == 4);
  for (std::size_t n = 0; n < 4; ++n) CHECK(got[n] == Approx(expected[n]).margin(0.01));
}

TEST_CASE("lecture via orient, Pitch Yaw Roll: axis2quat by pi/4 and by 45 degrees") {
  check_numbers("axis2quat --radians 1 0 0 0.7853981633974483",
                {0.9238795325112867, 0.3826834323650898, 0, 0}, kExact);
  check_numbers("axis2quat 1 0 0 45", {0.9238795325112867, 0.3826834323650898, 0, 0}, 0);
  check_numbers("axis2quat 0 1 0 -45", {0.9238795325112867, 0, -0.3826834323650898, 0}, 0);
  check_numbers("axis2quat 0 0 1 45", {0.9238795325112867, 0, 0, 0.3826834323650898}, 0);
}

TEST_CASE("lecture via orient, Pitch Yaw Roll: the slide's printout, digit for digit") {
  const auto r = run_orient(words("axis2quat --scalar-last --precision 6 1 0 0 45"));
  CHECK(r.out == "0.382683 0.000000 0.000000 0.923880\n");
  const auto y = run_orient(words("axis2quat --scalar-last --precision 6 0 1 0 -45"));
  CHECK(y.out == "0.000000 -0.382683 0.000000 0.923880\n");
}

TEST_CASE("lecture via orient, Smooth Interpolation: the two endpoints as quaternions") {
  check_numbers("euler2quat 90 90 0", {0.5, 0.5, 0.5, -0.5}, kExact);
  check_numbers("euler2quat 45 45 0",
                {0.8535533905932737, 0.3535533905932738, 0.3535533905932738, -0.14644660940672624},
                kExact);
}

// Homework verdicts on the lecture's R(45, 45, 45): q = (0.8446, 0.1913, 0.4619, 0.1913),
// M = [0.5 -0.1464 0.8536; 0.5 0.8536 -0.1464; -0.7071 0.5 0.5] (LECTURE.md).
namespace {
orient::test::Result check(const std::string& args) { return run_orient(words("check --from euler " + args)); }
bool has_line(const std::string& out, const std::string& line) { return out.find(line + "\n") != std::string::npos; }
}  // namespace

TEST_CASE("lecture homework: the answer twice too long is not a unit quaternion") {
  const auto r = check("--given quat 45 45 45  1.689 0.383 0.924 0.383");
  CHECK(r.status == 1);
  CHECK(r.out.rfind("wrong answer: not a unit quaternion (|q| = 2)\n", 0) == 0);
  CHECK(has_line(r.out, "expected, as 4 values (w x y z): 0.8446 0.1913 0.4619 0.1913"));
}

TEST_CASE("lecture homework: the matrix with its last row negated is a reflection, the slip named") {
  const auto r = check("--given mat 45 45 45  0.5 -0.1464 0.8536  0.5 0.8536 -0.1464  0.7071 -0.5 -0.5");
  CHECK(r.status == 1);
  CHECK(r.out.rfind("wrong answer: a reflection, not a rotation: determinant -1", 0) == 0);
  CHECK(has_line(r.out, "likely mistake: a slip: row 3 with its signs changed"));
  CHECK(has_line(r.out, "expected, as the matrix row by row: 0.5 -0.1464 0.8536 0.5 0.8536 -0.1464 -0.7071 0.5 0.5"));
}

TEST_CASE("lecture homework: one entry's sign slipped makes the matrix not orthogonal") {
  // m13 = -0.8536: columns 1 and 3 then have dot 0.5 (-0.8536) + 0.5 (-0.1464) ... off by
  // 2 (0.5)(0.8536) = 0.8536 from 0.
  const auto r = check("--given mat 45 45 45  0.5 -0.1464 -0.8536  0.5 0.8536 -0.1464  -0.7071 0.5 0.5");
  CHECK(r.status == 1);
  CHECK(r.out.rfind("wrong: m13 is -0.8536, expected 0.8536 to 4 decimals\n"
                    "(so the answer is not a rotation matrix (columns 1 and 3 are not orthogonal: dot -0.8536))\n", 0) == 0);
  CHECK(has_line(r.out, "likely mistake: a slip: m13 with the wrong sign"));
}

TEST_CASE("lecture homework: two quaternion components swapped, and one angle wrong") {
  // (x and y swapped is also another Euler sequence's answer, which is named instead; w
  // and y swapped is no convention's.)
  const auto swapped = check("--given quat 45 45 45  0.462 0.191 0.845 0.191");
  CHECK(swapped.status == 1);
  CHECK(has_line(swapped.out, "likely mistake: a slip: w and y swapped (read so, 0.0661 degrees apart)"));
  const auto angle = check("--given euler 45 45 45  45 40 45");
  CHECK(angle.status == 1);
  CHECK(has_line(angle.out, "likely mistake: a slip: beta is wrong: expected 45"));
  // A right answer still passes, and says what was expected.
  const auto right = check("--given quat 45 45 45  0.845 0.191 0.462 0.191");
  CHECK(right.status == 0);
  CHECK(has_line(right.out, "right to the 3 decimals given (expected 0.8446 0.1913 0.4619 0.1913)"));
}
