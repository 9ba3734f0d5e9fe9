#include "io/number.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>

#include "core/chars.hpp"
#include "core/constants.hpp"

namespace orient::io {

std::optional<double> parse_number(std::string_view text) {
  bool negative = false;
  bool signed_ = false;
  constexpr std::string_view kUnicodeMinus = "\xE2\x88\x92";
  if (text.empty()) return std::nullopt;
  if (text[0] == '+') {
    text.remove_prefix(1);  // from_chars takes '-' but not '+'
    signed_ = true;
  } else if (text.starts_with(kUnicodeMinus)) {
    negative = signed_ = true;
    text.remove_prefix(kUnicodeMinus.size());
  }
  // One sign at most: "+-1", "--1" and "-+1" stay invalid (from_chars takes one '-').
  if (text.empty() || text[0] == '+' ||
      (text[0] == '-' && (signed_ || text.size() < 2 || text[1] == '-' || text[1] == '+'))) {
    return std::nullopt;
  }
  double v = 0;
  const auto [end, ec] = chars::parse(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) {
    if (ec != std::errc::result_out_of_range || end != text.data() + text.size()) {
      return std::nullopt;
    }
    // A valid decimal beyond double's range: from_chars says only "out of range". strtod
    // (C locale: orient never calls setlocale) rounds it as every reader of the number
    // would: 1e-400 to 0, a subnormal to itself, 1e400 to infinity, which the finiteness
    // check then names with its sign.
    const std::string copy(text);
    v = std::strtod(copy.c_str(), nullptr);
  }
  return negative ? -v : v;
}

char* write_fixed(char* p, double v, int precision) {
  if (v == 0) v = 0;  // -0 -> 0
  char* const end = p + kMaxNumber;
  std::to_chars_result r = chars::fixed(p, end, v, precision);
  if (r.ec != std::errc()) return chars::shortest(p, end, v).ptr;  // a huge value: shortest
  // A tiny negative rounded to "-0.000" is written "0.000" (shortest text never rounds a
  // non-zero value to zero, and zero itself was made +0 above).
  const std::string_view text(p, static_cast<std::size_t>(r.ptr - p));
  if (text.starts_with('-') && text.find_first_of("123456789") == std::string_view::npos) {
    std::memmove(p, p + 1, text.size() - 1);
    --r.ptr;
  }
  return r.ptr;
}

namespace {

// A grid that takes nothing: every value fails the first test (a value at an exact scale).
constexpr Cleaner::Grid kNoGrid = {1, 1, true, -1, -1, std::numeric_limits<double>::quiet_NaN()};

// floor(log10(s)) exactly, for s in [1e-12, 1e12], by products that round alike in every
// build (a C library's log10 rounds the double below 100 up to 2, and not in every libm).
int decimal_exponent(double s) {
  int e = 0;
  double p = 1;
  if (s >= 1) {
    for (p = 10; p <= s; p *= 10) ++e;  // 10^e <= s < 10^(e+1), the powers exact
  } else {
    do {
      p *= 10;
      --e;
    } while (s * p < 1);
  }
  return e;
}

Cleaner::Grid grid(double scale) {
  if (!(scale >= 1e-12 && scale <= 1e12)) return kNoGrid;  // (and not NaN)
  const int k = decimal_exponent(scale) - kCleanDigits;
  double power = 1;  // 10^|k| <= 10^22: exact in a double
  for (int i = 0; i < (k < 0 ? -k : k); ++i) power *= 10;
  const double tolerance = kCleanTolerance * scale;
  const double steps_tolerance = (k < 0 ? tolerance * power : tolerance / power) * 1.000001;
  return {k < 0 ? power : 1 / power, power, k < 0, tolerance, steps_tolerance,
          std::numeric_limits<double>::quiet_NaN()};
}

}  // namespace

double clean(double v, double scale) {
  return Cleaner::snap(v, grid(scale));
}

Cleaner::Cleaner(std::vector<Scale> scales) : scales_(std::move(scales)) {
  for (const Scale& s : scales_) {
    grids_.push_back(s.kind == Scale::Kind::fixed ? grid(s.size) : kNoGrid);
    if (s.kind == Scale::Kind::fixed && s.half_open) {
      grids_.back().wrap = -s.size;
      wraps_ = true;
    }
    varying_ = varying_ || s.kind == Scale::Kind::vector || s.kind == Scale::Kind::own;
    vectors_ = vectors_ || s.kind == Scale::Kind::vector;
  }
}

void Cleaner::apply_general(std::span<const double> in, std::span<double> out) const {
  const std::size_t n = scales_.size();
  const std::size_t size = in.size();
  if (n == 0 || (size != n && size % n != 0)) {  // as it is
    std::copy(in.begin(), in.end(), out.begin());
    return;
  }
  if (!varying_) {  // fixed scales, a record of several rotations (--columns groups)
    for (std::size_t from = 0; from < size; from += n) apply(in.subspan(from, n), out.subspan(from, n));
    return;
  }
  for (std::size_t from = 0; from < size; from += n) {
    const std::span<const double> v = in.subspan(from, n);
    Grid vector;  // the grid at the length of this rotation's vector
    if (vectors_) {
      double squares = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (scales_[i].kind == Scale::Kind::vector) squares += v[i] * v[i];
      }
      vector = grid(std::sqrt(squares));
    }
    for (std::size_t i = 0; i < n; ++i) {
      double& o = out[from + i];
      switch (scales_[i].kind) {
        case Scale::Kind::exact: o = v[i]; break;
        case Scale::Kind::fixed:
          o = snap(v[i], grids_[i]);
          if (o == grids_[i].wrap) o = -o;
          break;
        case Scale::Kind::vector: o = snap(v[i], vector); break;
        case Scale::Kind::own: o = clean(v[i], std::abs(v[i])); break;
      }
    }
  }
}

void append_number(std::string& out, double v, int precision) {
  char buf[kMaxNumber];
  out.append(buf, static_cast<std::size_t>(write_number(buf, v, precision) - buf));
}

}  // namespace orient::io
