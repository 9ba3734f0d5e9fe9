#include "io/number.hpp"

#include <charconv>
#include <limits>
#include <system_error>

namespace orient::io {

std::optional<double> parse_number(std::string_view text) {
  bool negative = false;
  constexpr std::string_view kUnicodeMinus = "\xE2\x88\x92";
  if (text.starts_with(kUnicodeMinus)) {
    negative = true;
    text.remove_prefix(kUnicodeMinus.size());
  } else if (!text.empty() && (text[0] == '+' || text[0] == '-')) {
    negative = text[0] == '-';
    text.remove_prefix(1);
  }
  // from_chars takes no sign of its own here: "--1" and "+-1" stay invalid.
  if (text.empty() || text[0] == '-' || text[0] == '+') return std::nullopt;
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) {
    // Out of range (1e999): from_chars reports it; a rotation value that large is not
    // finite for our purposes, so say infinity and let the finiteness check name it.
    if (ec == std::errc::result_out_of_range && end == text.data() + text.size()) {
      v = std::numeric_limits<double>::infinity();
    } else {
      return std::nullopt;
    }
  }
  return negative ? -v : v;
}

void append_number(std::string& out, double v, int precision) {
  if (v == 0) v = 0;  // -0 -> 0
  char buf[64];
  std::to_chars_result r = precision < 0
                               ? std::to_chars(buf, buf + sizeof buf, v)
                               : std::to_chars(buf, buf + sizeof buf, v,
                                               std::chars_format::fixed, precision);
  if (r.ec != std::errc()) {  // only a huge fixed-point value; fall back to shortest
    r = std::to_chars(buf, buf + sizeof buf, v);
  }
  std::string_view text(buf, static_cast<std::size_t>(r.ptr - buf));
  // A tiny negative rounded to "-0.000" is written "0.000".
  if (text.starts_with('-') && text.find_first_of("123456789") == std::string_view::npos) {
    text.remove_prefix(1);
  }
  out.append(text);
}

}  // namespace orient::io
