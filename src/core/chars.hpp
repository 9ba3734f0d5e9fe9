// Doubles to and from text: std::from_chars and std::to_chars where the standard library
// has them for floating point (GCC's), and one portable implementation that gives the same
// text where it has not (emscripten's libc++, for the web page: web/README.md). Every
// number orient reads or writes goes through here.
#pragma once

#include <charconv>

namespace orient::chars {

/// std::from_chars(first, last, v) for a double, general format: an optional '-', digits
/// with an optional point and exponent, or inf, infinity, nan; no '+', no spaces, no hex.
/// Out of range (1e400, 1e-400): ec is result_out_of_range and v is unchanged.
std::from_chars_result parse(const char* first, const char* last, double& v);

/// std::to_chars(first, last, v): the shortest text that reads back as v, fixed or
/// scientific, whichever is shorter (fixed on a tie; a fixed integer is written exactly,
/// as libstdc++ does: 2^63 is 9223372036854775808).
std::to_chars_result shortest(char* first, char* last, double v);

/// std::to_chars(first, last, v, std::chars_format::fixed, precision).
std::to_chars_result fixed(char* first, char* last, double v, int precision);

/// The portable implementations (strtod and snprintf in the C locale, both correctly
/// rounded in glibc and musl): what the three above are without floating-point
/// charconv. Tested against the standard library's where it has it.
std::from_chars_result portable_parse(const char* first, const char* last, double& v);
std::to_chars_result portable_shortest(char* first, char* last, double v);
std::to_chars_result portable_fixed(char* first, char* last, double v, int precision);

#if !defined(__EMSCRIPTEN__)  // the standard library's, inline on the hot path
inline std::from_chars_result parse(const char* first, const char* last, double& v) {
  return std::from_chars(first, last, v);
}
inline std::to_chars_result shortest(char* first, char* last, double v) { return std::to_chars(first, last, v); }
inline std::to_chars_result fixed(char* first, char* last, double v, int precision) {
  return std::to_chars(first, last, v, std::chars_format::fixed, precision);
}
#endif

}  // namespace orient::chars
