#include "core/chars.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

namespace orient::chars {

#if defined(__EMSCRIPTEN__)  // libc++ without floating-point charconv (emscripten 3.1)
std::from_chars_result parse(const char* first, const char* last, double& v) {
  return portable_parse(first, last, v);
}
std::to_chars_result shortest(char* first, char* last, double v) { return portable_shortest(first, last, v); }
std::to_chars_result fixed(char* first, char* last, double v, int precision) {
  return portable_fixed(first, last, v, precision);
}
#endif

namespace {

bool digit(char c) { return c >= '0' && c <= '9'; }

// Copies `text` to [first, last), or says it does not fit, as std::to_chars does.
std::to_chars_result put(char* first, char* last, const char* text, std::size_t n) {
  if (static_cast<std::size_t>(last - first) < n) return {last, std::errc::value_too_large};
  std::memcpy(first, text, n);
  return {first + n, std::errc()};
}

// A decimal of n significant digits d1.d2...dn times 10^exp.
struct Decimal {
  char digits[24];
  int n = 0;
  int exp = 0;
};

// The n-digit decimal nearest a (> 0, finite): printf's %.*e, correctly rounded.
Decimal nearest(double a, int n) {
  char s[48];
  std::snprintf(s, sizeof s, "%.*e", n - 1, a);
  Decimal d;
  const char* c = s;
  for (; *c != 'e'; ++c) {
    if (*c != '.') d.digits[d.n++] = *c;
  }
  d.exp = std::atoi(c + 1);
  return d;
}

double value_of(const Decimal& d) {
  char s[48];
  int k = 0;
  s[k++] = d.digits[0];
  s[k++] = '.';
  for (int i = 1; i < d.n; ++i) s[k++] = d.digits[i];
  std::snprintf(s + k, sizeof s - static_cast<std::size_t>(k), "e%d", d.exp);
  return std::strtod(s, nullptr);
}

// The next decimal of as many digits up (1.99 -> 2.00, 9.99 -> 1.00e+1) or down
// (2.00 -> 1.99, 1.00 -> 9.99e-1: the grid below a power of ten is ten times finer).
void step(Decimal& d, bool up) {
  int i = d.n - 1;
  if (up) {
    for (; i >= 0 && d.digits[i] == '9'; --i) d.digits[i] = '0';
    if (i >= 0) {
      ++d.digits[i];
    } else {
      d.digits[0] = '1';
      ++d.exp;
    }
    return;
  }
  for (; d.digits[i] == '0'; --i) d.digits[i] = '9';  // (the first digit is not 0)
  --d.digits[i];
  if (d.digits[0] == '0') {
    std::memset(d.digits, '9', static_cast<std::size_t>(d.n));
    --d.exp;
  }
}

}  // namespace

std::from_chars_result portable_parse(const char* first, const char* last, double& v) {
  const char* p = first;
  const bool negative = p != last && *p == '-';
  if (negative) ++p;
  auto word = [&](const char* at, const char* w) -> const char* {  // w, any case, at `at`
    for (; *w != '\0'; ++w, ++at) {
      if (at == last || (*at | 0x20) != *w) return nullptr;
    }
    return at;
  };
  if (const char* end = word(p, "inf")) {
    const char* longer = word(p, "infinity");
    v = negative ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    return {longer != nullptr ? longer : end, std::errc()};
  }
  if (const char* end = word(p, "nan")) {
    if (end != last && *end == '(') {  // nan(n-char-sequence)
      const char* q = end + 1;
      while (q != last && (digit(*q) || ((*q | 0x20) >= 'a' && (*q | 0x20) <= 'z') || *q == '_')) ++q;
      if (q != last && *q == ')') end = q + 1;
    }
    v = std::copysign(std::numeric_limits<double>::quiet_NaN(), negative ? -1.0 : 1.0);
    return {end, std::errc()};
  }
  bool any = false, nonzero = false;
  for (; p != last && digit(*p); ++p) {
    any = true;
    nonzero = nonzero || *p != '0';
  }
  if (p != last && *p == '.') {
    for (++p; p != last && digit(*p); ++p) {
      any = true;
      nonzero = nonzero || *p != '0';
    }
  }
  if (!any) return {first, std::errc::invalid_argument};
  if (p != last && (*p == 'e' || *p == 'E')) {
    const char* q = p + 1;
    if (q != last && (*q == '+' || *q == '-')) ++q;
    if (q != last && digit(*q)) {
      while (q != last && digit(*q)) ++q;
      p = q;
    }
  }
  const std::string text(first, p);
  const double x = std::strtod(text.c_str(), nullptr);
  if (std::isinf(x) || (x == 0 && nonzero)) return {p, std::errc::result_out_of_range};
  v = x;
  return {p, std::errc()};
}

std::to_chars_result portable_shortest(char* first, char* last, double v) {
  const bool negative = std::signbit(v);
  if (std::isnan(v)) return negative ? put(first, last, "-nan", 4) : put(first, last, "nan", 3);
  if (std::isinf(v)) return negative ? put(first, last, "-inf", 4) : put(first, last, "inf", 3);
  if (v == 0) return negative ? put(first, last, "-0", 2) : put(first, last, "0", 1);
  const double a = std::abs(v);
  Decimal d;
  for (int n = 1; n <= 17; ++n) {  // the fewest digits that read back as a
    d = nearest(a, n);
    const double x = value_of(d);
    if (x == a) break;
    // The nearest n digits miss, but the interval of a may reach the next ones on the
    // other side (it is asymmetric at a power of two).
    Decimal other = d;
    step(other, x < a);
    if (value_of(other) == a) {
      d = other;
      break;
    }
  }
  while (d.n > 1 && d.digits[d.n - 1] == '0') --d.n;
  // Scientific d.ddde+XX against fixed; fixed on a tie.
  const int exp_digits = std::abs(d.exp) >= 100 ? 3 : 2;
  const int scientific = d.n + (d.n > 1 ? 1 : 0) + 2 + exp_digits;
  const int fixed_length = d.exp >= d.n - 1 ? d.exp + 1 : d.exp >= 0 ? d.n + 1 : d.n + 1 - d.exp;
  char text[400];
  int k = 0;
  if (negative) text[k++] = '-';
  if (fixed_length <= scientific) {
    if (d.exp >= d.n - 1) {  // an integer: its exact digits, as libstdc++ writes it
      k += std::snprintf(text + k, sizeof text - static_cast<std::size_t>(k), "%.0f", a);
    } else if (d.exp >= 0) {
      for (int i = 0; i < d.n; ++i) {
        text[k++] = d.digits[i];
        if (i == d.exp) text[k++] = '.';
      }
    } else {
      text[k++] = '0';
      text[k++] = '.';
      for (int i = 0; i < -d.exp - 1; ++i) text[k++] = '0';
      for (int i = 0; i < d.n; ++i) text[k++] = d.digits[i];
    }
  } else {
    text[k++] = d.digits[0];
    if (d.n > 1) text[k++] = '.';
    for (int i = 1; i < d.n; ++i) text[k++] = d.digits[i];
    k += std::snprintf(text + k, sizeof text - static_cast<std::size_t>(k), "e%c%0*d", d.exp < 0 ? '-' : '+',
                       exp_digits, std::abs(d.exp));
  }
  return put(first, last, text, static_cast<std::size_t>(k));
}

std::to_chars_result portable_fixed(char* first, char* last, double v, int precision) {
  char text[420];  // 309 integer digits, a sign, a point and up to 100 decimals
  if (precision < 0 || precision > 100) return {last, std::errc::value_too_large};
  const int k = std::snprintf(text, sizeof text, "%.*f", precision, v);
  return put(first, last, text, static_cast<std::size_t>(k));
}

}  // namespace orient::chars
