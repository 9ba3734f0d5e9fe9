#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "io/number.hpp"

using namespace orient::io;

TEST_CASE("parse_number: signs, points, exponents, inf and nan; nothing trailing") {
  CHECK(*parse_number("45") == 45);
  CHECK(*parse_number("-30") == -30);
  CHECK(*parse_number("+1.5") == 1.5);
  CHECK(*parse_number("-.5") == -0.5);
  CHECK(*parse_number("1e-3") == 0.001);
  CHECK(*parse_number("\xE2\x88\x92" "0.46") == -0.46);  // U+2212 from the slides
  CHECK(std::isinf(*parse_number("-inf")));
  CHECK(std::isnan(*parse_number("nan")));
  CHECK(std::isinf(*parse_number("1e999")));
  for (const char* bad : {"", "-", "+", "abc", "1,5", "1.5x", "--1", "+-1", " 1", "0x10"}) {
    INFO(bad);
    CHECK(!parse_number(bad));
  }
}

TEST_CASE("append_number: shortest text that reads back exactly, never -0") {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 1000; ++n) {
    const double v = u(rng);
    std::string s;
    append_number(s, v);
    CHECK(*parse_number(s) == v);
  }
  std::string s;
  append_number(s, -0.0);
  CHECK(s == "0");
  s.clear();
  append_number(s, 0.8446231986207332);
  CHECK(s == "0.8446231986207332");
}

TEST_CASE("append_number: --precision N digits after the point, and no -0.000") {
  std::string s;
  append_number(s, 0.38268343236508978, 6);
  CHECK(s == "0.382683");
  s.clear();
  append_number(s, -1e-9, 3);
  CHECK(s == "0.000");
  s.clear();
  append_number(s, -0.5, 0);
  CHECK(s == "0");  // -0.5 rounds half to even to -0, which is written 0
}
