#include "core/rational.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include "core/chars.hpp"

namespace orient {

namespace {

using i128 = Int128;

constexpr i128 kLimit = static_cast<i128>(1) << 120;  // past this, products may overflow

i128 gcd(i128 a, i128 b) {
  if (a < 0) a = -a;
  while (b != 0) {
    const i128 t = a % b;
    a = b;
    b = t < 0 ? -t : t;
  }
  return a;
}

Rational reduced(i128 num, i128 den) {
  if (den < 0) {
    num = -num;
    den = -den;
  }
  const i128 g = gcd(num, den);
  return g > 1 ? Rational{num / g, den / g} : Rational{num, den};
}

// "123.456e-7": digits, an optional point and digits, an optional exponent.
std::optional<Rational> parse_decimal(std::string_view t) {
  bool negative = false;
  std::size_t at = 0;
  if (at < t.size() && (t[at] == '-' || t[at] == '+')) negative = t[at++] == '-';
  i128 num = 0;
  int scale = 0;  // num * 10^-scale
  bool digits = false, point = false;
  for (; at < t.size(); ++at) {
    const char c = t[at];
    if (c == '.' && !point) {
      point = true;
    } else if (c >= '0' && c <= '9') {
      if (num > kLimit / 10) return std::nullopt;
      num = num * 10 + (c - '0');
      digits = true;
      if (point) ++scale;
    } else {
      break;
    }
  }
  if (!digits) return std::nullopt;
  if (at < t.size() && (t[at] == 'e' || t[at] == 'E')) {
    int e = 0;
    const auto [end, ec] = std::from_chars(t.data() + at + 1 + (t.size() > at + 1 && t[at + 1] == '+'), t.data() + t.size(), e);
    if (ec != std::errc() || end != t.data() + t.size() || e > 30 || e < -30) return std::nullopt;
    scale -= e;
    at = t.size();
  }
  if (at != t.size()) return std::nullopt;
  i128 den = 1;
  for (; scale > 0; --scale) {
    if (den > kLimit / 10) return std::nullopt;
    den *= 10;
  }
  for (; scale < 0; ++scale) {
    if (num > kLimit / 10) return std::nullopt;
    num *= 10;
  }
  return reduced(negative ? -num : num, den);
}

}  // namespace

std::optional<Rational> parse_rational(std::string_view text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) return parse_decimal(text);
  const std::optional<Rational> p = parse_decimal(text.substr(0, slash));
  const std::optional<Rational> q = parse_decimal(text.substr(slash + 1));
  if (!p || !q || q->num == 0) return std::nullopt;
  if (p->num > kLimit / q->den || q->num > kLimit / p->den) return std::nullopt;
  return reduced(p->num * q->den, p->den * q->num);
}

std::optional<Rational> rational_of(double x) {
  if (!std::isfinite(x) || std::abs(x) > 1e18) return std::nullopt;
  char buf[40];
  const auto r = chars::shortest(buf, buf + sizeof buf, x);
  return parse_decimal(std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)));
}

std::optional<Rational> add_multiple(const Rational& a, long long k, const Rational& b) {
  // a + k b = (a.num b.den + k b.num a.den) / (a.den b.den)
  const i128 kk = k;
  auto mul = [](i128 x, i128 y, i128& out) {
    if (x != 0 && (x > kLimit || x < -kLimit || y > kLimit / (x < 0 ? -x : x) || y < -kLimit / (x < 0 ? -x : x))) {
      return false;
    }
    out = x * y;
    return true;
  };
  i128 left = 0, kb = 0, right = 0, den = 0;
  if (!mul(a.num, b.den, left) || !mul(kk, b.num, kb) || !mul(kb, a.den, right) || !mul(a.den, b.den, den)) {
    return std::nullopt;
  }
  return reduced(left + right, den);
}

double to_double(const Rational& r) {
  // 40 significant digits of num / den, then from_chars, correctly rounded: a rational
  // with a denominator below 2^120 is never within 1e-40 (relative) of a point where
  // rounding changes unless it is such a point, and then the digits are exact.
  i128 n = r.num < 0 ? -r.num : r.num;
  const i128 d = r.den;
  std::string s = r.num < 0 ? "-" : "";
  const i128 whole = n / d;
  n %= d;
  std::string w;
  for (i128 x = whole; x > 0; x /= 10) w.insert(w.begin(), static_cast<char>('0' + static_cast<int>(x % 10)));
  s += w.empty() ? "0" : w;
  s += '.';
  int significant = static_cast<int>(w.size());
  for (int k = 0; k < 400 && n != 0 && (significant < 40 || k < 1); ++k) {
    n *= 10;
    const int digit = static_cast<int>(n / d);
    n %= d;
    s += static_cast<char>('0' + digit);
    if (significant > 0 || digit != 0) ++significant;
  }
  if (n != 0) s += '1';  // a tail below the last digit: never a tie
  double out = 0;
  chars::parse(s.data(), s.data() + s.size(), out);
  return out;
}

bool less(const Rational& a, const Rational& b) {
  // a.num b.den < b.num a.den, exactly while the products fit (every grid of a few
  // decimals does); beyond, by the nearest doubles.
  constexpr i128 small = static_cast<i128>(1) << 62;
  auto fits = [&](i128 x) { return x < small && x > -small; };
  if (fits(a.num) && fits(a.den) && fits(b.num) && fits(b.den)) return a.num * b.den < b.num * a.den;
  return to_double(a) < to_double(b);
}

}  // namespace orient
