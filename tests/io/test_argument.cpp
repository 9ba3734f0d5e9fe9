#include <catch2/catch.hpp>

#include "io/text.hpp"

using namespace orient::io;

TEST_CASE("append_argument: commas and trailing commas as pasted from a slide") {
  Record rec;
  std::size_t n = 0;
  for (const char* a : {"-0.46,", "-0.21,", "-0.41,", "0.75"}) append_argument(rec, a, n);
  CHECK(rec.values == std::vector<double>{-0.46, -0.21, -0.41, 0.75});
  append_argument(rec, "1,2,3", n);
  CHECK(rec.values.size() == 7);
  CHECK(rec.columns.back() == 7);
  CHECK_THROWS_AS(append_argument(rec, "1,,x", n), InputError);
}

TEST_CASE("Position: SOURCE:LINE:COLUMN, and value numbers on the command line") {
  CHECK(Position{"poses.csv", 12, 7}.text() == "poses.csv:12:7");
  CHECK(Position{"poses.csv", 12, 0}.text() == "poses.csv:12");
  CHECK(Position{"command line", 0, 2}.text() == "command line: value 2");
}

namespace {
std::vector<double> values(const char* arg, orient::AngleUnit unit = orient::AngleUnit::degrees) {
  Record rec;
  std::size_t n = 0;
  append_argument(rec, arg, n, unit);
  return rec.values;
}
}  // namespace

TEST_CASE("append_argument: angles as students write them, in the command's unit") {
  using orient::AngleUnit;
  // Multiples of pi are radians: c pi is c * 180 degrees, exactly.
  CHECK(values("pi/4") == std::vector<double>{45});
  CHECK(values("\xCF\x80/4") == std::vector<double>{45});  // the letter pi
  CHECK(values("-pi/2") == std::vector<double>{-90});
  CHECK(values("\xE2\x88\x92pi/2") == std::vector<double>{-90});  // the Unicode minus
  CHECK(values("2*pi/3") == std::vector<double>{120});
  CHECK(values("0.25pi") == std::vector<double>{45});
  CHECK(values("pi") == std::vector<double>{180});
  CHECK(values("pi/4", AngleUnit::radians) == std::vector<double>{0.78539816339744828});  // M_PI/4 exactly
  // Degrees.
  CHECK(values("45\xC2\xB0") == std::vector<double>{45});
  CHECK(values("45deg") == std::vector<double>{45});
  CHECK(values("180deg", AngleUnit::radians) == std::vector<double>{3.141592653589793});
  // A plain fraction is a number.
  CHECK(values("1/4") == std::vector<double>{0.25});
  for (const char* bad : {"pi*pi", "1/0", "pie", "2pi3", "4*", "deg", "45 deg5"}) {
    INFO(bad);
    CHECK_THROWS_AS(values(bad), InputError);
  }
}

TEST_CASE("append_argument: lists in one argument, quoted or bracketed as numpy prints them") {
  CHECK(values("0 0 45") == std::vector<double>{0, 0, 45});
  CHECK(values("[0.5, 0.5, 0.5, 0.5]") == std::vector<double>{0.5, 0.5, 0.5, 0.5});
  CHECK(values("[[0,-1,0],[1,0,0],[0,0,1]]") == std::vector<double>{0, -1, 0, 1, 0, 0, 0, 0, 1});
  CHECK(values("[[ 0. -1.  0.]\n [ 1.  0.  0.]\n [ 0.  0.  1.]]") == std::vector<double>{0, -1, 0, 1, 0, 0, 0, 0, 1});
  CHECK(values("(1, 0, 0)") == std::vector<double>{1, 0, 0});
}
