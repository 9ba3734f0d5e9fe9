// Exact times: decimals and fractions as rationals, rounded once. The expected doubles of
// k / n are IEEE divisions of exact integers, which are correctly rounded.
#include <catch2/catch.hpp>

#include "core/rational.hpp"

using namespace orient;

namespace {
bool is(const std::optional<Rational>& r, long long num, long long den) {
  return r && r->num == num && r->den == den;
}
}  // namespace

TEST_CASE("rational: decimals and fractions, in lowest terms") {
  CHECK(is(parse_rational("0.1"), 1, 10));
  CHECK(is(parse_rational("30"), 30, 1));
  CHECK(is(parse_rational("1/30"), 1, 30));
  CHECK(is(parse_rational("-7/2"), -7, 2));
  CHECK(is(parse_rational("2.5e-3"), 1, 400));
  CHECK(is(parse_rational("30000/1001"), 30000, 1001));
  CHECK(is(parse_rational("0.0333333"), 333333, 10000000));
  CHECK(is(parse_rational("+.5"), 1, 2));
  for (const char* bad : {"", "abc", "1/0", "1e400", "0x10", "1/", "/2", "1.2.3", "1e"}) {
    INFO(bad);
    CHECK_FALSE(parse_rational(bad).has_value());
  }
}

TEST_CASE("rational: to_double rounds once") {
  for (long long n : {3LL, 7LL, 10LL, 30LL, 60LL, 1001LL}) {
    for (long long k = -200; k <= 200000; k += 7) {
      CHECK(to_double(Rational{k, n}) == static_cast<double>(k) / static_cast<double>(n));
    }
  }
  CHECK(to_double(*add_multiple(Rational{0, 1}, 3, Rational{1, 10})) == 0.3);
  CHECK(to_double(*add_multiple(*rational_of(0.1), 2, Rational{1, 10})) == 0.3);  // 0.1 as written
  CHECK(is(rational_of(0.1), 1, 10));
  CHECK(is(rational_of(-1.5), -3, 2));
  CHECK(less(Rational{1, 3}, Rational{1, 2}));
  CHECK_FALSE(less(Rational{2, 4}, Rational{1, 2}));
}
