// Numbers in and out: std::from_chars / std::to_chars, nothing locale-dependent.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/chars.hpp"
#include "core/types.hpp"

namespace orient::io {

/// A decimal number: optional sign (+, - or the Unicode minus U+2212 that slides use),
/// digits with optional point and exponent, or inf / nan. nullopt for anything else,
/// including trailing characters.
std::optional<double> parse_number(std::string_view text);

/// Appends v as the shortest text that reads back to the same double, or with exactly
/// `precision` digits after the point when precision >= 0. Never writes "-0".
void append_number(std::string& out, double v, int precision = -1);

/// The same written at `p`, which has room for kMaxNumber bytes; returns the end.
/// (Inline: the shortest form is every writer's hot path, four calls a quaternion.)
inline constexpr std::size_t kMaxNumber = 64;
char* write_fixed(char* p, double v, int precision);
inline char* write_number(char* p, double v, int precision = -1) {
  if (precision >= 0) return write_fixed(p, v, precision);
  // -0 + 0 is +0 (IEEE 754, rounding to nearest), and v + 0 is v for every other v:
  // one addition, where a test of v == 0 cost five instructions a number. (Without
  // -ffast-math, which orient is never built with, the compiler keeps it.)
  return chars::shortest(p, p + kMaxNumber, v + 0.0).ptr;
}
/// Every value written at `p`, `separator` between them (room for kMaxNumber + 1 bytes a
/// value); returns the end. The flat record of every writer.
inline char* write_numbers(char* p, std::span<const double> values, char separator, int precision = -1) {
  for (std::size_t n = 0; n < values.size(); ++n) {
    if (n != 0) *p++ = separator;
    p = write_number(p, values[n], precision);
  }
  return p;
}

/// The decimal a computed value stands for, at `scale`: the nearest double to the decimal
/// with no digit below 10^(floor(log10 scale) - kCleanDigits) that is within
/// kCleanTolerance * scale of v, or v itself when there is none (or when the scale is
/// below 1e-12 or above 1e12, or v is not finite). Written shortest, such a decimal has
/// at most 15 significant digits, so it prints as itself: 29.999999999999993 at 180 is
/// 30, 2.2e-16 at 1 is 0 (never -0: the writers write +0).
double clean(double v, double scale);

/// clean() over a record's output values, each at its Scale (core/types.hpp): `scales`
/// describes one rotation's values and repeats over a record of several (--columns
/// groups). Values of an exact scale, or a record whose count is not a multiple, are left
/// as they are.
class Cleaner {
 public:
  explicit Cleaner(std::vector<Scale> scales);
  /// Writes the values of `in` cleaned to `out` (the same size; it may be `in`).
  /// (Inline for one rotation of fixed scales, every record of most commands.)
  void apply(std::span<const double> in, std::span<double> out) const {
    if (varying_ || in.size() != grids_.size() || in.empty()) {
      apply_general(in, out);
      return;
    }
    for (std::size_t i = 0; i < in.size(); ++i) {
      const double o = snap(in[i], grids_[i]);
      out[i] = o == grids_[i].wrap ? -o : o;  // (never true of NaN: no wrap)
    }
  }
  void apply(std::span<double> values) const { apply(values, values); }

  /// false when apply() would leave every value of `in` as it is: no value is near a grid
  /// decimal (snap's division is not reached) or at a wrap. Conservative: true may still
  /// change nothing. (Inline, without branches on the values: most computed values are far
  /// from every short decimal, and their record is then written without a copy.)
  /// (snap's test of 15 digits is left out: beyond them `near` may be true, which is
  /// conservative; an infinity or NaN compares false.)
  bool changes(std::span<const double> in) const {
    if (varying_ || in.size() != grids_.size()) return true;
    bool near = false;
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Grid& g = grids_[i];
      const double steps = in[i] * g.multiplier;
      const double n = (steps + kRound) - kRound;
      near |= std::abs(steps - n) <= g.steps_tolerance + std::abs(steps) * 0x1p-51;
    }
    if (wraps_) {
      for (std::size_t i = 0; i < in.size(); ++i) near |= in[i] == grids_[i].wrap;
    }
    return near;
  }

  /// The grid of decimals at one scale, 10^k, computed once for fixed scales.
  struct Grid {
    double multiplier = 1;       // 10^-k: v * multiplier is v's count of grid steps
    double power = 1;            // 10^|k|, exact
    bool fine = true;            // k < 0: a decimal is n / power, else n * power
    double tolerance = -1;       // how far v may be from the decimal
    double steps_tolerance = -1; // the same in grid steps, rounded up (< 0: no grid)
    double wrap = std::numeric_limits<double>::quiet_NaN();  // -size of a half-open scale
  };

  /// v at grid g: the grid decimal within g's tolerance of v, or v.
  // The nearest integer: below 2^51, adding 1.5 * 2^52 (where doubles are integers) rounds
  // to one, ties to even, and subtracting it again is exact. (std::rint does the same in
  // four times the instructions; orient is never built with -ffast-math, which would fold it.)
  static constexpr double kRound = 0x1.8p52;

  static double snap(double v, const Grid& g) {
    // The count of grid steps v / 10^k, within 2^-51 |steps| of the exact quotient (for a
    // coarse grid, 1/10^k is rounded too). When v is within the tolerance (far below half a
    // step) of a grid decimal, its nearest integer is that decimal's count n, and
    // n / 10^-k (or n * 10^k) is the double nearest the decimal, correctly rounded as both
    // are exact.
    const double steps = v * g.multiplier;
    if (!(std::abs(steps) < 1e15)) return v;  // beyond 15 digits (or not finite)
    // The nearest integer (kRound).
    const double n = (steps + kRound) - kRound;
    // Most values are far from every grid decimal: in steps, farther than the tolerance plus
    // the rounding of `steps`. Only the others pay the division and the exact test.
    if (std::abs(steps - n) > g.steps_tolerance + std::abs(steps) * 0x1p-51) return v;
    const double d = g.fine ? n / g.power : n * g.power;
    return std::abs(d - v) <= g.tolerance ? d : v;
  }

 private:
  void apply_general(std::span<const double> in, std::span<double> out) const;
  std::vector<Scale> scales_;
  std::vector<Grid> grids_;  // per scale: its grid when fixed
  bool vectors_ = false;     // whether any scale is a vector's length
  bool varying_ = false;     // ... or any is a vector's or a value's own
  bool wraps_ = false;       // whether any fixed scale is half open
};

}  // namespace orient::io
