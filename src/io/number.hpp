// Numbers in and out: std::from_chars / std::to_chars, nothing locale-dependent.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace orient::io {

/// A decimal number: optional sign (+, - or the Unicode minus U+2212 that slides use),
/// digits with optional point and exponent, or inf / nan. nullopt for anything else,
/// including trailing characters.
std::optional<double> parse_number(std::string_view text);

/// Appends v as the shortest text that reads back to the same double, or with exactly
/// `precision` digits after the point when precision >= 0. Never writes "-0".
void append_number(std::string& out, double v, int precision = -1);

/// The same written at `p`, which has room for kMaxNumber bytes; returns the end.
inline constexpr std::size_t kMaxNumber = 64;
char* write_number(char* p, double v, int precision = -1);

}  // namespace orient::io
