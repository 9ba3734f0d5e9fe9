// Times as robots and animators write them, exactly: a time field's text (an integer of
// nanoseconds, 1403636579758555392; epoch seconds with nine decimals; frame numbers) read
// without rounding, compared and subtracted exactly, sampled on exact grids, and written
// back in the input's form.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/rational.hpp"

namespace orient {

/// A time's text read exactly: "1403636579758555392", "1700000000.123456789", "0.5",
/// "-2", "1.5e3". nullopt for anything else (not a decimal, beyond 2^120).
std::optional<Rational> parse_time(std::string_view text);

/// A time written as the inputs write times: an integer for a whole one; the exact
/// decimal when it terminates (1700000000.173456789, 0.25); else the shortest decimal of
/// the nearest double (k/30).
std::string time_text(const Rational& t);

/// Exact comparison of any two rationals: -1, 0 or 1.
int compare(const Rational& a, const Rational& b);

/// a - b, a * b, a / b exactly; nullopt beyond 2^120 (or b = 0 for a division).
std::optional<Rational> difference(const Rational& a, const Rational& b);
std::optional<Rational> product(const Rational& a, const Rational& b);
std::optional<Rational> quotient(const Rational& a, const Rational& b);

/// What the time field counts (--time-unit): seconds, milli-, micro- or nanoseconds, or
/// frames (at the rate --fps gives).
enum class TimeUnit { s, ms, us, ns, frames };
std::optional<TimeUnit> parse_time_unit(std::string_view name);
std::string_view time_unit_name(TimeUnit u);
/// Every unit's name, in the enum's order ("us" is also read as "\u00b5s").
std::span<const std::string_view> time_unit_names();

/// A time option's value (--dt, --start, --end, --at): a decimal or a fraction p/q, and
/// the unit it carries when it ends in one (10ms, 0.5s, 1000000ns); `decimals`: the digits
/// after the point of a decimal without an exponent (-1 for a fraction or an exponent).
struct Quantity {
  Rational value;
  std::optional<TimeUnit> unit;  // s ms us ns; nullopt when none is written
  int decimals = -1;
};
std::optional<Quantity> parse_quantity(std::string_view text);

/// How many of `unit` a second holds: 1, 1000, 10^6, 10^9, or `fps` for frames.
Rational per_second(TimeUnit unit, const Rational& fps);

/// The simplest fraction p/q (q <= 10000) that decimal `d`, written with `decimals`
/// digits after the point, is a rounding of, when it is not that fraction itself:
/// 0.0333333 of 1/30, 0.0416667 of 1/24. nullopt for a short exact decimal (0.25 is 1/4
/// itself, 0.1 is 1/10) or when no such fraction is within half a unit of its last digit.
std::optional<Rational> rounded_fraction(const Rational& d, int decimals);

}  // namespace orient
