// orient's own sin, cos, atan2 and hypot (src/core/libm.hpp). Expected values: C's special
// values (C17 Annex F.10), published digits (sin and cos of 1e22, Ng's "Argument
// reduction for huge arguments: good to the last bit", 1992; mpmath at 40 digits for the
// rest), closed forms, and the
// platform's long double functions (64 bits of mantissa on x86-64, 11 more than a
// double's) as the reference for the errors in ulps. That the web page's build computes
// the same bits is tests/web's corpus.
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <limits>
#include <random>

#include "core/libm.hpp"

using namespace orient;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.141592653589793116;  // pi rounded to double

bool same_bits(double a, double b) { return a == b && std::signbit(a) == std::signbit(b); }

// |got - exact| in units of the last place of the exact value rounded to double.
double ulps(double got, long double exact) {
  const double r = std::fabs(static_cast<double>(exact));
  const double ulp = std::nextafter(r, kInf) - r;
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / static_cast<long double>(ulp));
}

struct Errors {
  double max = 0;
  long rounded = 0, count = 0;  // correctly rounded (the exact value's nearest double)
  void add(double got, long double exact) {
    max = std::max(max, ulps(got, exact));
    rounded += got == static_cast<double>(exact);
    ++count;
  }
  double rounded_share() const { return static_cast<double>(rounded) / static_cast<double>(count); }
};

bool long_double_is_a_reference() {
  if (LDBL_MANT_DIG >= 64) return true;
  WARN("long double has " << LDBL_MANT_DIG << " bits here: no reference for the errors in ulps");
  return false;
}
}  // namespace

TEST_CASE("libm sin and cos: C's special values, the sign of zero") {
  CHECK(same_bits(libm::sin(0.0), 0.0));
  CHECK(same_bits(libm::sin(-0.0), -0.0));
  CHECK(same_bits(libm::sin_small(-0.0), -0.0));
  CHECK(libm::cos(0.0) == 1.0);
  CHECK(libm::cos(-0.0) == 1.0);
  CHECK(std::isnan(libm::sin(kInf)));
  CHECK(std::isnan(libm::cos(-kInf)));
  CHECK(std::isnan(libm::sin(kNan)));
  const libm::SinCosPair sc = libm::sincos(kInf);
  CHECK((std::isnan(sc.sin) && std::isnan(sc.cos)));
  CHECK(libm::sin(1e-300) == 1e-300);  // sin x = x below 2^-26
  CHECK(libm::sin(5e-324) == 5e-324);
}

TEST_CASE("libm sin and cos: the published digits of huge and near-multiple-of-pi arguments") {
  // Ng 1992: sin(1e22) = -0.8522008497671888017727..., cos(1e22) = 0.5232147853951389454975...
  // (the literals are the exact digits: the compiler rounds them to the nearest double).
  CHECK(libm::sin(1e22) == -0.8522008497671888017727058937530293682618);
  CHECK(libm::cos(1e22) == 0.5232147853951389454975944733847094921409);
  // sin of pi rounded is pi's rounding error, pi - fl(pi) = 1.2246467991473531772e-16;
  // cos of pi/2 rounded is half of it.
  CHECK(libm::sin(kPi) == 1.2246467991473532e-16);
  CHECK(libm::cos(kPi / 2) == 6.123233995736766e-17);
  CHECK(libm::sin(-kPi) == -1.2246467991473532e-16);
  CHECK(libm::cos(kPi) == -1.0);
  // 2^1023 and the largest double reach the end of the table of 2/pi.
  CHECK(std::abs(libm::sin(DBL_MAX)) <= 1.0);
  const libm::SinCosPair big = libm::sincos(DBL_MAX);
  CHECK(big.sin * big.sin + big.cos * big.cos == Approx(1.0).margin(1e-15));
}

TEST_CASE("libm sincos is sin and cos, bit for bit, for every size of argument") {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> exponent(-30, 300);
  for (int k = 0; k < 20000; ++k) {
    const double x = std::pow(10.0, exponent(gen) / 10) * (k % 2 ? 1 : -1);
    const libm::SinCosPair sc = libm::sincos(x);
    INFO("x = " << x);
    REQUIRE(same_bits(sc.sin, libm::sin(x)));
    REQUIRE(same_bits(sc.cos, libm::cos(x)));
  }
}

TEST_CASE("libm sin and cos: within 1 ulp (fdlibm's bound) from 1e-3 to 1e30 radians") {
  if (!long_double_is_a_reference()) return;
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> quarter(-0.7853981633974483, 0.7853981633974483);
  std::uniform_real_distribution<double> exponent(-30, 300);
  Errors small, any;
  for (int k = 0; k < 200000; ++k) {
    const double x = quarter(gen);
    small.add(libm::sin_small(x), sinl(x));
    small.add(libm::cos_small(x), cosl(x));
    const double y = std::pow(10.0, exponent(gen) / 10) * (k % 2 ? 1 : -1);
    any.add(libm::sin(y), sinl(y));
    any.add(libm::cos(y), cosl(y));
  }
  CHECK(small.max < 1.0);
  CHECK(any.max < 1.0);
  // fdlibm rounds about 97% of them correctly (glibc 99.8%): a conversion's products and
  // sums round 3 to 5 more times, so the written values differ little (bench/README.md).
  CHECK(small.rounded_share() > 0.95);
  CHECK(any.rounded_share() > 0.95);
}

TEST_CASE("libm atan2: C's special values") {
  CHECK(same_bits(libm::atan2(0.0, 1.0), 0.0));
  CHECK(same_bits(libm::atan2(-0.0, 1.0), -0.0));
  CHECK(same_bits(libm::atan2(0.0, 0.0), 0.0));
  CHECK(libm::atan2(0.0, -0.0) == kPi);
  CHECK(libm::atan2(-0.0, -0.0) == -kPi);
  CHECK(libm::atan2(0.0, -1.0) == kPi);
  CHECK(libm::atan2(1.0, 0.0) == kPi / 2);
  CHECK(libm::atan2(-1.0, -0.0) == -kPi / 2);
  CHECK(libm::atan2(1.0, kInf) == 0.0);
  CHECK(libm::atan2(1.0, -kInf) == kPi);
  CHECK(libm::atan2(kInf, kInf) == kPi / 4);
  CHECK(libm::atan2(-kInf, -kInf) == -3 * kPi / 4);
  CHECK(libm::atan2(kInf, 1.0) == kPi / 2);
  CHECK(std::isnan(libm::atan2(kNan, 1.0)));
  CHECK(std::isnan(libm::atan2(1.0, kNan)));
}

TEST_CASE("libm atan2: the closed forms of the diagonals, and arguments of any size") {
  CHECK(libm::atan2(1.0, 1.0) == 0.7853981633974483);   // pi/4 rounded
  CHECK(libm::atan2(1.0, -1.0) == 2.356194490192345);   // 3 pi/4 rounded
  CHECK(libm::atan2(-1.0, -1.0) == -2.356194490192345);
  CHECK(libm::atan2(1e300, 1e300) == 0.7853981633974483);
  CHECK(libm::atan2(1e-300, 1e-300) == 0.7853981633974483);
  // atan2(1, fl(sqrt 3)) = 0.52359877559829889816481778506384... (mpmath, 40 digits),
  // rounded: pi/6 moved by sqrt's rounding.
  CHECK(libm::atan2(1.0, std::sqrt(3.0)) == 0.5235987755982988981648177850638415361537);
  CHECK(libm::atan2(1e-320, 1.0) == 1e-320);  // atan t = t below t's last bit
  CHECK(libm::atan2(1e-300, -1.0) == kPi);
  CHECK(libm::atan2(1e300, 1e-300) == kPi / 2);
}

TEST_CASE("libm atan2: within 0.7 ulp, correctly rounded in 99% of cases, every quadrant") {
  if (!long_double_is_a_reference()) return;
  std::mt19937_64 gen(13);
  std::uniform_real_distribution<double> uniform(-5, 5), exponent(-60, 60);
  Errors e;
  for (int k = 0; k < 200000; ++k) {
    const double y = uniform(gen), x = uniform(gen);
    e.add(libm::atan2(y, x), atan2l(y, x));
    const double b = uniform(gen) * std::pow(10.0, exponent(gen) / 5), a = uniform(gen);  // ratios to 1e24
    e.add(libm::atan2(a, b), atan2l(a, b));
  }
  CHECK(e.max < 0.7);
  CHECK(e.rounded_share() > 0.99);
}

TEST_CASE("libm hypot: exact cases, no overflow or underflow, C's special values") {
  CHECK(libm::hypot(3.0, 4.0) == 5.0);
  CHECK(libm::hypot(-5.0, 12.0) == 13.0);
  CHECK(libm::hypot(0.0, -2.5) == 2.5);
  CHECK(libm::hypot(3e300, 4e300) == 5e300);
  CHECK(libm::hypot(3e-300, 4e-300) == 5e-300);
  CHECK(libm::hypot(1.0, 1e-30) == 1.0);
  CHECK(libm::hypot(1.0, 1.0) == 1.4142135623730951);  // sqrt(2) rounded
  CHECK(libm::hypot(kInf, kNan) == kInf);
  CHECK(libm::hypot(kNan, -kInf) == kInf);
  CHECK(std::isnan(libm::hypot(kNan, 1.0)));
  CHECK(libm::hypot(2.0, 3.0, 6.0) == 7.0);
  CHECK(libm::hypot(1e200, 2e200, 2e200) == 3e200);
}

TEST_CASE("libm hypot: within 0.5 ulp and some, correctly rounded in 99.9% of cases") {
  if (!long_double_is_a_reference()) return;
  std::mt19937_64 gen(17);
  std::uniform_real_distribution<double> uniform(-5, 5);
  Errors e;
  for (int k = 0; k < 200000; ++k) {
    const double x = uniform(gen), y = uniform(gen);
    e.add(libm::hypot(x, y), hypotl(x, y));
  }
  CHECK(e.max < 0.51);
  CHECK(e.rounded_share() > 0.999);
}

TEST_CASE("libm asin and acos: the closed forms") {
  CHECK(libm::asin(1.0) == kPi / 2);
  CHECK(libm::asin(-1.0) == -kPi / 2);
  CHECK(same_bits(libm::asin(-0.0), -0.0));
  CHECK(libm::acos(1.0) == 0.0);
  CHECK(libm::acos(-1.0) == kPi);
  CHECK(libm::acos(0.0) == kPi / 2);
  CHECK(libm::asin(0.5) == 0.5235987755982988730771072305465838140329);  // pi/6 (mpmath), rounded
  CHECK(std::isnan(libm::asin(1.5)));
}

TEST_CASE("libm ten_to_minus: the doubles nearest 10^-n, as the compiler reads the decimals") {
  CHECK(libm::ten_to_minus(0) == 1.0);
  CHECK(libm::ten_to_minus(1) == 0.1);
  CHECK(libm::ten_to_minus(4) == 0.0001);
  CHECK(libm::ten_to_minus(17) == 0.00000000000000001);
  CHECK(libm::ten_to_minus(40) == 1e-40);
  CHECK(libm::ten_to_minus(45) == Approx(1e-45).epsilon(1e-15));
  CHECK(libm::ten_to_minus(400) == 0.0);
}
