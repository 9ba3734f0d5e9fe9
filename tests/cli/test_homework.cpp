// Homework verdicts a student can trust (issue 23): an answer rounded to places is right
// when each value is the expected one rounded so, give or take one in the last place,
// after the representation's equivalences; a wrong matrix entry is named; values as
// students write them. Expected values in closed form: 90 degrees about z is
// q = (1/sqrt 2, 0, 0, 1/sqrt 2), axis (0, 0, 1) and 90, rotation vector (0, 0, pi/2);
// Rz(30) has the entries cos 30 = 0.8660 and sin 30 = 0.5.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "support/process.hpp"

using orient::test::has;
using orient::test::numbers;
using orient::test::Result;
using orient::test::run_orient;
using orient::test::words;

namespace {

Result check(const std::string& args) {
  return run_orient(words("check " + args));
}

}  // namespace

TEST_CASE("homework: the issue's two cases, with the decimals named") {
  const Result q = check("--from euler --given quat 30 45 60  0.82 0.02 0.44 0.36");
  CHECK(q.status == 0);
  CHECK(q.out == "right to the 2 decimals given (expected 0.8224 0.0223 0.4397 0.3604)\n");
  // 0.7 for every 0.7071 of Rz(45): right to the one decimal given, and it says so.
  const Result m = check("--from euler --given mat 0 0 45  0.7 -0.7 0 0.7 0.7 0 0 0 1");
  CHECK(m.status == 0);
  CHECK(m.out == "right to the 1 decimal given (expected 0.7071 -0.7071 0 0.7071 0.7071 0 0 0 1)\n");
  // One entry not to the others' 4 decimals: named, never absorbed by a projection.
  const Result one = check("--from euler --given mat 0 0 45  0.7 -0.7071 0 0.7071 0.7071 0 0 0 1");
  CHECK(one.status == 1);
  CHECK(one.out.rfind("wrong: m11 is 0.7, expected 0.7071 to 4 decimals\n", 0) == 0);
}

TEST_CASE("homework: one unit off in the last place is right, two are wrong, in every representation") {
  struct Case {
    const char* given;
    const char* right;
    const char* one_off;
    const char* two_off;
  };
  const Case cases[] = {
      {"quat", "0.71 0 0 0.71", "0.72 0 0 0.71", "0.73 0 0 0.71"},
      {"euler", "0.0 0.0 90.0", "0.0 0.0 90.1", "0.0 0.0 90.2"},
      {"axis", "0.00 0.00 1.00 90.00", "0.00 0.00 1.00 90.01", "0.00 0.00 1.00 90.02"},
      {"rotvec", "0.00 0.00 1.57", "0.00 0.00 1.58", "0.00 0.00 1.59"},
  };
  for (const Case& c : cases) {
    INFO(c.given);
    const std::string q = std::string("--from euler --given ") + c.given + " 0 0 90  ";
    CHECK(check(q + c.right).status == 0);
    CHECK(has(check(q + c.right).out, "right to the "));
    CHECK(check(q + c.one_off).status == 0);
    const Result two = check(q + c.two_off);
    CHECK(two.status == 1);
    CHECK(has(two.out, "wrong: "));
  }
  // A matrix: Rz(30) to 2 decimals, m11 = 0.87; 0.88 one off; 0.89 two off, named.
  const std::string m = "--from euler --given mat 0 0 30  ";
  CHECK(check(m + "0.87 -0.50 0.00 0.50 0.87 0.00 0.00 0.00 1.00").status == 0);
  CHECK(check(m + "0.88 -0.50 0.00 0.50 0.87 0.00 0.00 0.00 1.00").status == 0);
  const Result two = check(m + "0.89 -0.50 0.00 0.50 0.87 0.00 0.00 0.00 1.00");
  CHECK(two.status == 1);
  CHECK(two.out.rfind("wrong: m11 is 0.89, expected 0.87 to 2 decimals\n", 0) == 0);
}

TEST_CASE("homework: equivalent answers are right: -q, the other Euler solution, a reversed axis, a vector the other way") {
  CHECK(check("--from euler --given quat 0 0 90  -0.71 0 0 -0.71").status == 0);
  // (a + 180, 180 - b, c + 180) = (180, 180, 270): the same rotation, 270 written -90.
  CHECK(check("--from euler --given euler 0 0 90  180.0 180.0 -90.0").status == 0);
  CHECK(check("--from euler --given axis 0 0 90  0.00 0.00 -1.00 -90.00").status == 0);
  CHECK(check("--from euler --given axis 0 0 90  0.00 0.00 -1.00 270.00").status == 0);
  // pi/2 about z is also (pi/2 - 2 pi) = -4.7124 about z.
  CHECK(check("--from euler --given rotvec 0 0 90  0.00 0.00 -4.71").status == 0);
  // An answer to full precision is judged in degrees (--tolerance), as are whole numbers.
  CHECK(check("--from euler --given quat 0 0 90  0.7071067811865476 0 0 0.7071067811865476").out.rfind("same rotation", 0) == 0);
  CHECK(check("--from euler --given euler 0 0 90  0 0 90").status == 0);
}

TEST_CASE("homework: values as students write them, on the command line and in a CSV field") {
  const std::string s = "0.7071067811865476";
  // sqrt(N), its root sign, a product or quotient with pi and one root, units with or without a space.
  CHECK(run_orient({"quat2euler", "sqrt(2)/2", "0", "0", "\xE2\x88\x9A" "2/2"}).out == "0 0 90\n");
  CHECK(run_orient({"quat2euler", "1/sqrt(2)", "0", "0", "sqrt(2)/2"}).out == "0 0 90\n");
  CHECK(run_orient({"euler2quat", "0", "0", "pi/2"}).out == s + " 0 0 " + s + "\n");
  CHECK(run_orient({"euler2quat", "0", "0", "1.5707963267948966rad"}).out == s + " 0 0 " + s + "\n");
  CHECK(run_orient({"euler2quat", "0", "0", "90 deg"}).out == s + " 0 0 " + s + "\n");
  CHECK(run_orient({"euler2quat", "0", "0", "90", "deg"}).out == s + " 0 0 " + s + "\n");
  CHECK(run_orient({"euler2quat", "0", "0", "90 \xC2\xB0"}).out == s + " 0 0 " + s + "\n");
  const std::vector<double> r = numbers(run_orient({"euler2quat", "--radians", "0", "0", "90deg"}).out);  // (pi/2 rad)
  REQUIRE(r.size() == 4);
  CHECK(std::abs(r[0] - std::sqrt(0.5)) < 1e-15);
  CHECK(std::abs(r[3] - std::sqrt(0.5)) < 1e-15);
  // cos 30 = sqrt(3)/2, and a negative root: Rz(-60) has m12 = sqrt(3)/2.
  const std::vector<double> q = numbers(run_orient({"quat2euler", "sqrt(3)/2", "0", "0", "-1/2"}).out);
  CHECK(q == std::vector<double>{0, 0, -60});
  CHECK(numbers(run_orient({"quat2euler", "-sqrt(3)/2", "0", "0", "1/2"}).out) == std::vector<double>{0, 0, -60});  // (-q)
  // In CSV fields, with a header and without.
  CHECK(run_orient(words("euler2quat"), "alpha,beta,gamma\n0,0,pi/2\n").out == "w,x,y,z\n" + s + ",0,0," + s + "\n");
  CHECK(run_orient(words("euler2quat"), "0,0,90 deg\n").out == s + ",0,0," + s + "\n");
  CHECK(run_orient(words("euler2quat"), "0,0,1.5707963267948966rad\n").out == s + ",0,0," + s + "\n");
  CHECK(run_orient(words("quat2euler"), "sqrt(2)/2,0,0,\xE2\x88\x9A" "2/2\n").out == "0,0,90\n");
  // Anything else is not a number, named.
  CHECK(has(run_orient({"euler2quat", "0", "0", "sqrt(2)^2"}).err, "not a number: \"sqrt(2)^2\""));
  CHECK(has(run_orient({"euler2quat", "0", "0", "sqrt(2)*sqrt(3)"}).err, "not a number"));
}

TEST_CASE("homework: a numpy-printed matrix is one record on standard input") {
  const std::vector<double> q = numbers(run_orient(words("mat2quat"), "[[ 0. -1.  0.]\n [ 1.  0.  0.]\n [ 0.  0.  1.]]\n").out);
  REQUIRE(q.size() == 4);  // 90 degrees about z
  CHECK(std::abs(q[0] - std::sqrt(0.5)) < 1e-15);
  CHECK((q[1] == 0 && q[2] == 0));
  CHECK(std::abs(q[3] - std::sqrt(0.5)) < 1e-15);
  CHECK(run_orient(words("quat2euler"), "[0.70710678 0.         0.         0.70710678]\n").out == "0 0 90\n");  // (w = z)
}
