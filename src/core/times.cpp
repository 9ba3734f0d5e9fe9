#include "core/times.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "core/chars.hpp"

namespace orient {

namespace {

using i128 = Int128;

constexpr i128 kLimit = static_cast<i128>(1) << 120;

i128 magnitude(i128 x) {
  return x < 0 ? -x : x;
}

i128 gcd(i128 a, i128 b) {
  a = magnitude(a);
  b = magnitude(b);
  while (b != 0) {
    const i128 t = a % b;
    a = b;
    b = t;
  }
  return a;
}

std::optional<Rational> make(i128 num, i128 den) {
  if (den == 0) return std::nullopt;
  if (den < 0) {
    num = -num;
    den = -den;
  }
  const i128 g = gcd(num, den);
  if (g > 1) {
    num /= g;
    den /= g;
  }
  if (magnitude(num) > kLimit || den > kLimit) return std::nullopt;
  return Rational{num, den};
}

bool multiply(i128 a, i128 b, i128& out) {
  return !__builtin_mul_overflow(a, b, &out) && magnitude(out) <= kLimit;
}

std::string digits(i128 x) {  // x >= 0
  std::string s;
  do {
    s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(x % 10)));
    x /= 10;
  } while (x > 0);
  return s;
}

}  // namespace

std::optional<Rational> parse_time(std::string_view text) {
  if (text.find('/') != std::string_view::npos) return std::nullopt;
  return parse_rational(text);
}

std::string time_text(const Rational& t) {
  const bool negative = t.num < 0;
  const i128 n = magnitude(t.num);
  // (The sign is inserted, not prefixed with "-" + s: GCC 12's -Wrestrict misfires there.)
  auto signed_text = [negative](std::string s) {
    if (negative) s.insert(s.begin(), '-');
    return s;
  };
  if (t.den == 1) return signed_text(digits(n));
  // A terminating decimal: the denominator's only factors 2 and 5.
  i128 d = t.den;
  int places = 0;
  while (d % 10 == 0) d /= 10, ++places;
  int twos = 0, fives = 0;
  while (d % 2 == 0) d /= 2, ++twos;
  while (d % 5 == 0) d /= 5, ++fives;
  if (d == 1) {
    const int more = twos > fives ? twos : fives;  // times 10^more / (2^twos 5^fives) is whole
    i128 factor = 1;
    for (int k = 0; k < more - twos; ++k) factor *= 2;
    for (int k = 0; k < more - fives; ++k) factor *= 5;
    i128 whole = 0;
    if (multiply(n, factor, whole)) {
      std::string s = digits(whole);
      const std::size_t point = static_cast<std::size_t>(places + more);
      if (s.size() <= point) s.insert(0, point + 1 - s.size(), '0');
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(s.size() - point), '.');
      while (s.back() == '0') s.pop_back();
      if (s.back() == '.') s.pop_back();
      return signed_text(std::move(s));
    }
  }
  char buf[40];
  const auto r = chars::shortest(buf, buf + sizeof buf, to_double(t));
  return std::string(buf, r.ptr);
}

int compare(const Rational& a, const Rational& b) {
  // By whole parts, then the remainders' reciprocals: exact for any sizes (Euclid).
  i128 an = a.num, ad = a.den, bn = b.num, bd = b.den;
  int sign = 1;
  for (;;) {
    i128 qa = an / ad, qb = bn / bd;  // (towards zero: floor them)
    if (an % ad != 0 && an < 0) --qa;
    if (bn % bd != 0 && bn < 0) --qb;
    if (qa != qb) return qa < qb ? -sign : sign;
    const i128 ra = an - qa * ad, rb = bn - qb * bd;  // in [0, den)
    if (ra == 0 || rb == 0) {
      if (ra == rb) return 0;
      return ra == 0 ? -sign : sign;
    }
    // ra/ad < rb/bd  <=>  ad/ra > bd/rb: compare the reciprocals, the order flipped.
    an = ad;
    ad = ra;
    bn = bd;
    bd = rb;
    sign = -sign;
  }
}

std::optional<Rational> difference(const Rational& a, const Rational& b) {
  const i128 g = gcd(a.den, b.den);
  i128 left = 0, right = 0, den = 0;
  if (!multiply(a.num, b.den / g, left) || !multiply(b.num, a.den / g, right) || !multiply(a.den / g, b.den, den)) {
    return std::nullopt;
  }
  return make(left - right, den);
}

std::optional<Rational> product(const Rational& a, const Rational& b) {
  const i128 g1 = gcd(a.num, b.den), g2 = gcd(b.num, a.den);
  i128 num = 0, den = 0;
  const i128 d1 = g1 == 0 ? 1 : g1, d2 = g2 == 0 ? 1 : g2;
  if (!multiply(a.num / d1, b.num / d2, num) || !multiply(a.den / d2, b.den / d1, den)) return std::nullopt;
  return make(num, den);
}

std::optional<Rational> quotient(const Rational& a, const Rational& b) {
  if (b.num == 0) return std::nullopt;
  return product(a, Rational{b.num < 0 ? -b.den : b.den, magnitude(b.num)});
}

namespace {
constexpr std::string_view kTimeUnitNames[] = {"s", "ms", "us", "ns", "frames"};  // TimeUnit's order
}

std::span<const std::string_view> time_unit_names() {
  return kTimeUnitNames;
}

std::optional<TimeUnit> parse_time_unit(std::string_view name) {
  if (name == "\xC2\xB5s") return TimeUnit::us;
  for (std::size_t k = 0; k < std::size(kTimeUnitNames); ++k) {
    if (name == kTimeUnitNames[k]) return static_cast<TimeUnit>(k);
  }
  return std::nullopt;
}

std::string_view time_unit_name(TimeUnit u) {
  return kTimeUnitNames[static_cast<std::size_t>(u)];
}

std::optional<Quantity> parse_quantity(std::string_view text) {
  Quantity q;
  for (const TimeUnit u : {TimeUnit::ms, TimeUnit::us, TimeUnit::ns, TimeUnit::s}) {  // (s last: ms ends in s)
    const std::string_view name = time_unit_name(u);
    if (text.size() > name.size() && text.ends_with(name)) {
      text.remove_suffix(name.size());
      q.unit = u;
      break;
    }
  }
  if (!q.unit && text.size() > 3 && text.ends_with("\xC2\xB5s")) {
    text.remove_suffix(3);
    q.unit = TimeUnit::us;
  }
  const std::optional<Rational> v = parse_rational(text);
  if (!v) return std::nullopt;
  q.value = *v;
  const std::size_t point = text.find('.');
  if (text.find_first_of("/eE") == std::string_view::npos) {
    q.decimals = point == std::string_view::npos ? 0 : static_cast<int>(text.size() - point - 1);
  }
  return q;
}

Rational per_second(TimeUnit unit, const Rational& fps) {
  switch (unit) {
    case TimeUnit::s: return {1, 1};
    case TimeUnit::ms: return {1000, 1};
    case TimeUnit::us: return {1000000, 1};
    case TimeUnit::ns: return {1000000000, 1};
    case TimeUnit::frames: return fps;
  }
  return {1, 1};
}

std::optional<Rational> rounded_fraction(const Rational& d, int decimals) {
  if (decimals <= 0 || d.num <= 0) return std::nullopt;
  i128 ten = 1;  // 10^decimals
  for (int k = 0; k < decimals; ++k) {
    if (ten > kLimit / 10) return std::nullopt;
    ten *= 10;
  }
  // The smallest q whose nearest p/q is within half a unit of the last digit; a
  // fraction, not the decimal's own digits, only when q is far below 10^(decimals/2)
  // (every decimal is that near some p/q with q about 10^(decimals/2): those say nothing).
  for (i128 q = 1; q <= 10000 && q * q * 100 <= ten; ++q) {
    i128 dq = 0, twice = 0;
    if (!multiply(d.num, q, dq) || !multiply(dq, 2, twice)) return std::nullopt;
    const i128 p = (twice + d.den) / (2 * d.den);  // round(d q)
    i128 pd = 0, error = 0, bound = 0;
    if (!multiply(p, d.den, pd) || !multiply(magnitude(dq - pd), 2 * ten, error) || !multiply(d.den, q, bound)) {
      return std::nullopt;
    }
    if (dq == pd) return std::nullopt;  // the decimal is p/q itself: exact
    if (error <= bound) return make(p, q);
  }
  return std::nullopt;
}

}  // namespace orient
