#include "io/number.hpp"

#include <charconv>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>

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
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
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

char* write_number(char* p, double v, int precision) {
  if (v == 0) v = 0;  // -0 -> 0
  char* const end = p + kMaxNumber;
  if (precision < 0) return std::to_chars(p, end, v).ptr;
  std::to_chars_result r = std::to_chars(p, end, v, std::chars_format::fixed, precision);
  if (r.ec != std::errc()) return std::to_chars(p, end, v).ptr;  // a huge value: shortest
  // A tiny negative rounded to "-0.000" is written "0.000" (shortest text never rounds a
  // non-zero value to zero, and zero itself was made +0 above).
  const std::string_view text(p, static_cast<std::size_t>(r.ptr - p));
  if (text.starts_with('-') && text.find_first_of("123456789") == std::string_view::npos) {
    std::memmove(p, p + 1, text.size() - 1);
    --r.ptr;
  }
  return r.ptr;
}

void append_number(std::string& out, double v, int precision) {
  char buf[kMaxNumber];
  out.append(buf, static_cast<std::size_t>(write_number(buf, v, precision) - buf));
}

}  // namespace orient::io
