// The portable number text (core/chars.hpp: what the web build uses, where the standard
// library has no floating-point charconv) gives the bytes of libstdc++'s std::to_chars and
// std::from_chars: checked here against them, on the values that decide the format
// (powers of ten and two, integers past 2^53, the fixed/scientific tie, subnormals) and on
// random doubles of every exponent and random short decimals.
#include <catch2/catch.hpp>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/chars.hpp"

namespace {

std::string std_shortest(double v) {
  char b[400];
  return std::string(b, std::to_chars(b, b + sizeof b, v).ptr);
}
std::string portable_shortest(double v) {
  char b[400];
  return std::string(b, orient::chars::portable_shortest(b, b + sizeof b, v).ptr);
}
std::string std_fixed(double v, int p) {
  char b[420];
  return std::string(b, std::to_chars(b, b + sizeof b, v, std::chars_format::fixed, p).ptr);
}
std::string portable_fixed(double v, int p) {
  char b[420];
  return std::string(b, orient::chars::portable_fixed(b, b + sizeof b, v, p).ptr);
}

// Both parses of `text`: the same value (bit for bit), end and error.
void same_parse(const std::string& text) {
  double a = -7, b = -7;
  const auto ra = std::from_chars(text.data(), text.data() + text.size(), a);
  const auto rb = orient::chars::portable_parse(text.data(), text.data() + text.size(), b);
  INFO("'" << text << "'");
  CHECK(ra.ec == rb.ec);
  CHECK(ra.ptr - text.data() == rb.ptr - text.data());
  if (!std::isnan(a)) CHECK(std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b));
  CHECK(std::isnan(a) == std::isnan(b));
}

}  // namespace

TEST_CASE("chars: the portable shortest text is libstdc++'s on the values that decide the format") {
  const double max = std::numeric_limits<double>::max();
  std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 0.1, 0.3, 1.0 / 3, 100, 1e15, 1e16, 1e17, 1e21, 1e22, 1e23,
                                9223372036854775808.0, 123456789012345680000.0, 12345678901234567890.0,
                                5e-324, -5e-324, 2.2250738585072014e-308, max, -max, 0.7071067811865476,
                                0.8660254037844387, 1e-5, 1.5e-5, 123456.789, 1e-7, 1.234e-7,
                                std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (int e = -1074; e <= 1023; ++e) {  // every power of two: the asymmetric intervals
    values.push_back(std::ldexp(1.0, e));
    values.push_back(std::nextafter(std::ldexp(1.0, e), 0.0));
  }
  for (int e = -323; e <= 308; ++e) {  // every power of ten and its neighbours
    const double p = std::pow(10.0, e);
    values.insert(values.end(), {p, std::nextafter(p, 0.0), std::nextafter(p, max), 9.5 * p, 1.25 * p});
  }
  for (double v : values) {
    INFO(std_shortest(v));
    CHECK(portable_shortest(v) == std_shortest(v));
  }
  CHECK(portable_shortest(std::numeric_limits<double>::quiet_NaN()) == std_shortest(std::numeric_limits<double>::quiet_NaN()));
}

TEST_CASE("chars: the portable shortest and fixed texts are libstdc++'s on random doubles") {
  std::mt19937_64 random(20261218);
  std::uniform_int_distribution<int> digits(1, 17), precision(0, 17);
  int mismatches = 0;
  for (int k = 0; k < 400000; ++k) {
    double v = std::bit_cast<double>(random());  // every exponent alike
    if (!std::isfinite(v)) continue;
    if (k % 2 == 1) {  // a short decimal, as orient's results and inputs mostly are
      char b[40];
      std::snprintf(b, sizeof b, "%.*g", digits(random), v);
      v = std::strtod(b, nullptr);
    }
    if (portable_shortest(v) != std_shortest(v)) {
      if (++mismatches <= 10) FAIL_CHECK(std_shortest(v) << " written " << portable_shortest(v));
    }
    int e = 0;
    const double small = std::ldexp(std::frexp(v, &e), std::abs(e) % 70 - 20);  // fixed of a printable size
    const int p = precision(random);
    if (portable_fixed(small, p) != std_fixed(small, p)) {
      if (++mismatches <= 10) FAIL_CHECK(std_fixed(small, p) << " written " << portable_fixed(small, p));
    }
  }
  CHECK(mismatches == 0);
}

TEST_CASE("chars: the portable parse reads what std::from_chars reads, and stops where it stops") {
  for (const char* text : {"0", "-0", "1", "-1.5", "1.", ".5", "-.5", ".", "-", "", "+1", " 1", "1e5", "1E-5",
                           "1e", "1e+", "1e-x", "2.5e+3x", "0x1p3", "inf", "-INF", "infinity", "infinit",
                           "nan", "-nan", "NaN(123)", "nan(", "1e400", "-1e400", "1e-400", "4.9e-324",
                           "2.4703282292062328e-324", "2.4703282292062327e-324", "1.7976931348623158e308",
                           "00012.5000", "1,5", "1_0", "9007199254740993", "0.30000000000000004"}) {
    same_parse(text);
  }
  std::mt19937_64 random(7);
  for (int k = 0; k < 200000; ++k) {
    char b[40];
    std::snprintf(b, sizeof b, "%.*g", static_cast<int>(random() % 19), std::bit_cast<double>(random()));
    same_parse(b);
  }
}
