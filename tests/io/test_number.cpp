#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "core/constants.hpp"
#include "io/fields.hpp"
#include "io/number.hpp"

using namespace orient::io;
using orient::kPi;

TEST_CASE("parse_number: signs, points, exponents, inf and nan, nothing trailing") {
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

// clean(): the decimal a computed value stands for. The expected values are decimals read
// by from_chars (the double nearest them), never clean's own arithmetic.
namespace {

double decimal(const std::string& text) {
  return *parse_number(text);
}

std::string shortest(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

}  // namespace

TEST_CASE("clean: the issue's numbers print as the decimals they stand for") {
  CHECK(shortest(clean(29.999999999999993, 180)) == "30");   // Blender's 30 through three.js's order
  CHECK(shortest(clean(30.000000000000004, 180)) == "30");
  CHECK(shortest(clean(-9.999999999999998, 180)) == "-10");  // after gimbal lock
  CHECK(shortest(clean(5.62e-16, 180)) == "0");
  CHECK(shortest(clean(-5.62e-16, 180)) == "0");             // never -0
  CHECK(shortest(clean(2.220446049250313e-16, 1)) == "0");   // an exact rotation's matrix
  CHECK(shortest(clean(0.49999999999999994, 1)) == "0.5");
  CHECK(shortest(clean(-0.49999999999999994, 1)) == "-0.5");
  CHECK(shortest(clean(1.0000000000000002, 1)) == "1");
  CHECK(shortest(clean(1.5707963267948966 + 2.220446049250313e-16, kPi)) == "1.5707963267948968");
  // Values that stand for no short decimal are written exactly: cos 30, 1/sqrt 2, pi/2.
  for (double v : {0.8660254037844387, 0.7071067811865476, 0.7071067811865475, 1.5707963267948966,
                   0.1913417161825449, 54.735610317245346}) {
    CHECK(clean(v, 1) == v);
    CHECK(clean(v, 180) == v);
  }
}

TEST_CASE("clean: within 2^-47 of the scale, and only decimals with 10 digits below it") {
  // 30 + n ulps of 30 (2^-48): the tolerance at 180 is 180 * 2^-47 = 360 of them, exactly.
  const double ulp30 = std::ldexp(1.0, -48);
  CHECK(clean(30 + 360 * ulp30, 180) == 30);
  CHECK(clean(30 - 360 * ulp30, 180) == 30);
  CHECK(clean(30 + 361 * ulp30, 180) == 30 + 361 * ulp30);
  // At scale 1 the grid is 1e-10: 0.7071067812 is a short decimal, 0.70710678119 is not.
  CHECK(clean(decimal("0.7071067812") + 1e-15, 1) == decimal("0.7071067812"));
  CHECK(clean(decimal("0.70710678119") + 1e-15, 1) == decimal("0.70710678119") + 1e-15);
  // At 180 the grid is 1e-8 degrees: 12.3456789 is short.
  CHECK(clean(decimal("12.3456789") + 4e-14, 180) == decimal("12.3456789"));
  // Not finite, or a scale outside 1e-12 .. 1e12: as it is.
  CHECK(std::isnan(clean(std::nan(""), 1)));
  CHECK(std::isinf(clean(INFINITY, 1)));
  CHECK(clean(1e-13 + 1e-30, 1e-13) == 1e-13 + 1e-30);
  CHECK(clean(1e13 + 0.001, 1e13) == 1e13 + 0.001);
}

TEST_CASE("clean: random decimals with rounding noise come back, farther ones stay") {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> places(0, 9), noise(-30, 30);
  for (const double scale : {1.0, 180.0, kPi}) {
    const int below = scale == 180.0 ? 8 : 10;  // the grid: 10^(floor(log10 scale) - 10)
    for (int n = 0; n < 2000; ++n) {
      // A decimal m / 10^j with j <= the grid's digits, up to two half turns.
      const int j = std::min(below, places(rng) + (scale == 180.0 ? 0 : 1));
      long long p10 = 1;
      for (int i = 0; i < j; ++i) p10 *= 10;
      const long long limit = p10 * (scale == 180.0 ? 360 : 4);  // up to two half turns
      const long long m = std::uniform_int_distribution<long long>(-limit, limit)(rng);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s%lld.%0*lld", m < 0 ? "-" : "", std::llabs(m) / p10, j, std::llabs(m) % p10);
      const std::string text = buf;
      const double d = decimal(text);
      const double near = d + noise(rng) * std::ldexp(scale, -52);  // within 31 * 2^-52 * scale
      const double far = d + (noise(rng) < 0 ? -40 : 40) * std::ldexp(scale, -52);
      INFO(text << " at " << scale);
      CHECK(clean(near, scale) == d);
      CHECK(clean(far, scale) == far);
      CHECK(clean(clean(near, scale), scale) == clean(near, scale));
    }
  }
}

TEST_CASE("clean: any value moves by at most the tolerance, to a decimal of the grid") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const double scale : {1.0, 180.0, kPi, 1e-6, 3e5}) {
    for (int n = 0; n < 5000; ++n) {
      const double v = u(rng) * scale;
      const double c = clean(v, scale);
      CHECK(std::abs(c - v) <= std::ldexp(scale, -47));
      if (c != v) {  // the double nearest a decimal with no digit below the grid
        const int k = static_cast<int>(std::floor(std::log10(scale))) - 10;
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.*f", std::max(0, -k), c);
        CHECK(decimal(buf) == c);
      }
    }
  }
}

TEST_CASE("Cleaner: each value at its scale, repeated over groups") {
  using K = orient::Scale::Kind;
  const orient::Scale unit{K::fixed, 1}, vec{K::vector, 0}, own{K::own, 0}, exact{};
  SECTION("fixed and exact") {
    std::vector<double> v = {0.49999999999999994, 2.220446049250313e-16, 0.30000000000000004, 0.49999999999999994,
                             1.0000000000000002, -1e-17, 0.30000000000000004, 0.49999999999999994};
    Cleaner({unit, unit, exact, unit}).apply(v);  // two groups of four
    CHECK(v == std::vector<double>{0.5, 0, 0.30000000000000004, 0.5, 1, 0, 0.30000000000000004, 0.5});
  }
  SECTION("a vector at its length: a rotated point, a translation in a matrix") {
    std::vector<double> p = {6.123233995736766e-17, 1, 0};
    Cleaner({vec, vec, vec}).apply(p);
    CHECK(p == std::vector<double>{0, 1, 0});
    std::vector<double> m = {1, 2.220446049250313e-16, 2.0000000000000004, 1000};  // r, r, t, t
    Cleaner({unit, unit, vec, vec}).apply(m);
    CHECK(m == std::vector<double>{1, 0, 2, 1000});
    std::vector<double> tiny = {1e-20, 3e-37, 2e-20};  // a length below 1e-12: exact
    Cleaner({vec, vec, vec}).apply(tiny);
    CHECK(tiny == std::vector<double>{1e-20, 3e-37, 2e-20});
  }
  SECTION("half open: an Euler angle cleaned to -180 is 180, the same angle in (-180, 180]") {
    const orient::Scale angle{K::fixed, 180, true}, plain{K::fixed, 180};
    std::vector<double> v = {-179.99999999999997, 179.99999999999997, -179.999999999998, -90.00000000000001};
    Cleaner({angle, angle, angle, angle}).apply(v);
    CHECK(v == std::vector<double>{180, 180, -179.999999999998, -90});  // (2e-12 from -180: beyond 1.28e-12)
    std::vector<double> w = {-179.99999999999997};
    Cleaner({plain}).apply(w);
    CHECK(w == std::vector<double>{-180});
  }
  SECTION("own: a value at its own size") {
    std::vector<double> v = {0.30000000000000004, 52.50000000000001, 1e-17};
    Cleaner({own, own, own}).apply(v);
    CHECK(v == std::vector<double>{0.3, 52.5, 1e-17});
  }
  SECTION("a count that is not a multiple of the scales: as it is") {
    std::vector<double> v = {0.49999999999999994, 0.49999999999999994, 0.49999999999999994};
    Cleaner({unit, unit}).apply(v);
    CHECK(v == std::vector<double>(3, 0.49999999999999994));
  }
}

TEST_CASE("Cleaner::changes: true whenever apply changes a value, false far from every grid decimal") {
  using K = orient::Scale::Kind;
  const orient::Scale unit{K::fixed, 1}, angle{K::fixed, 180, true}, exact{};
  const Cleaner quat({unit, unit, unit, unit}), euler({angle, angle, angle});
  // Far from the grid (1e-10 at 1, 1e-8 at 180): nothing to clean, and changes() says so.
  CHECK_FALSE(quat.changes(std::vector<double>{0.7316888688738209, 0.46112678128371586, -0.12345678901234567, 0.3141592653589793}));
  CHECK_FALSE(euler.changes(std::vector<double>{12.345678912345, -179.1234567891234, 0.123456789123}));
  // One value near a decimal, or at the wrap (-180 is written 180): true.
  CHECK(quat.changes(std::vector<double>{0.7316888688738209, 0.49999999999999994, -0.12345678901234567, 0.3141592653589793}));
  CHECK(quat.changes(std::vector<double>{2.220446049250313e-16, 0.46112678128371586, -0.12345678901234567, 0.3141592653589793}));
  CHECK(euler.changes(std::vector<double>{12.345678912345, -180, 0.123456789123}));
  // In radians -pi is not a grid decimal: the wrap alone makes it pi.
  const Cleaner radians({orient::Scale{K::fixed, kPi, true}});
  std::vector<double> minus_pi = {-kPi};
  CHECK(radians.changes(minus_pi));
  radians.apply(minus_pi);
  CHECK(minus_pi == std::vector<double>{kPi});
  // Exact scales have no grid: false. Groups (a count of another size): apply() decides, true.
  CHECK_FALSE(Cleaner({exact, exact}).changes(std::vector<double>{0.1, 0.2}));
  CHECK(quat.changes(std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8}));
  // The property the writers rely on: changes() false means apply() leaves every value as it is.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> noise(-60, 60), digits(0, 12);
  int unchanged = 0, changed = 0;
  for (int n = 0; n < 20000; ++n) {
    std::vector<double> v(4), w(3);
    for (double& x : v) x = n % 2 == 0 ? u(rng) : std::round(u(rng) * std::pow(10, digits(rng))) / std::pow(10, digits(rng)) + noise(rng) * 0x1p-52;
    for (double& x : w) x = n % 2 == 0 ? 180 * u(rng) : std::round(180 * u(rng)) + noise(rng) * 0x1p-45;
    for (auto [cleaner, values] : {std::pair{&quat, v}, std::pair{&euler, w}}) {
      std::vector<double> out = values;
      cleaner->apply(out);
      if (!cleaner->changes(values)) {
        ++unchanged;
        INFO(values[0] << " " << values[1] << " " << values[2]);
        CHECK(out == values);
      } else if (out != values) {
        ++changed;
      }
    }
  }
  CHECK(unchanged > 5000);  // both cases were exercised
  CHECK(changed > 5000);
}

TEST_CASE("json_number_end: the longest prefix in RFC 8259's number grammar") {
  using orient::io::detail::is_json_number;
  using orient::io::detail::json_number_end;
  // -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?, matched by hand: an optional part
  // that does not complete leaves the end before it.
  struct Case {
    const char* text;
    std::size_t from, end;
  };
  for (const Case c : {Case{"0", 0, 1}, {"-0", 0, 2}, {"12.50", 0, 5}, {"1e5", 0, 3}, {"1E+2", 0, 4},
                       {"-0.5e-1", 0, 7}, {"01", 0, 1}, {"1.", 0, 1}, {"1.e5", 0, 1}, {"1e", 0, 1},
                       {"1e+", 0, 1}, {"1.2.3", 0, 3}, {"-", 0, 0}, {"+1", 0, 0}, {".5", 0, 0},
                       {"[3.25,", 1, 5}, {"x-7]", 1, 3}, {"", 0, 0}}) {
    INFO(c.text);
    CHECK(json_number_end(c.text, c.from) == c.end);
  }
  CHECK(is_json_number("-0.5e-1"));
  for (const char* bad : {"", "01", "1.", "1e", "+1", ".5", "1.2.3", "nan", "-"}) {
    INFO(bad);
    CHECK(!is_json_number(bad));
  }
}
