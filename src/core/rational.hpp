// Exact times for sampling grids: decimals and fractions as rationals, so that sample k
// of a grid is start + k dt rounded once (--dt 0.1 writes 0.3, --fps 30 writes 0.1 at
// frame 3), never accumulated.
#pragma once

#include <optional>
#include <string_view>

namespace orient {

/// GCC's 128-bit integer (__extension__: not ISO C++, and said so once, here).
__extension__ typedef __int128 Int128;

/// num / den, den > 0, in lowest terms. 128-bit: a decimal of up to 18 digits after the
/// point times a frame count below 2^60 stays exact.
struct Rational {
  Int128 num = 0;
  Int128 den = 1;
};

/// "0.1", "-2.5e-3", "30", "1/30", "-7/2": the exact rational; nullopt for anything else
/// (a zero denominator, too many digits, not a number).
std::optional<Rational> parse_rational(std::string_view text);

/// The rational of the shortest decimal that reads back as x: what x was written as
/// (0.1 for the double nearest 1/10). nullopt for a non-finite x or one beyond 1e18.
std::optional<Rational> rational_of(double x);

/// a + k b, exactly; nullopt on overflow.
std::optional<Rational> add_multiple(const Rational& a, long long k, const Rational& b);

/// The double nearest r (rounded once).
double to_double(const Rational& r);

/// a < b, a == b.
bool less(const Rational& a, const Rational& b);

}  // namespace orient
