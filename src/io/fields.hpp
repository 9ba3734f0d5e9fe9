// Helpers shared by the CSV and JSON readers and writers (not part of the io interface).
#pragma once

#include <string>
#include <string_view>

#include "io/format.hpp"

namespace orient::io::detail {

/// The first of spec.layouts whose input names are all present by `has(name)`, for
/// flat (not nested) layouts. nullptr if none.
template <class Has>
const Layout* find_flat_layout(const InputSpec& spec, Has has) {
  for (const Layout& l : spec.layouts) {
    if (l.nested) continue;
    bool all = !l.in.empty();
    for (const std::string& name : l.in) all = all && has(name);
    if (all) return &l;
  }
  return nullptr;
}

/// "w,x,y,z or quat": what a named record must hold, for messages.
std::string expected_names(const InputSpec& spec);

/// A CSV field as written: quoted when it holds a comma, a quote, a line break, or
/// leading or trailing spaces.
void append_csv_field(std::string& out, std::string_view text);

/// The text of a raw CSV field: quotes removed, "" read as ".
std::string csv_unquote(std::string_view raw);

/// A JSON string literal of `text` (escaped as needed).
void append_json_string(std::string& out, std::string_view text);

/// Whether `text` is a JSON number as it stands (so it can be written unquoted).
bool is_json_number(std::string_view text);

/// The length (1 to 4) of the valid UTF-8 sequence starting at s[i], or 0 if none does:
/// no overlong forms, no surrogates, nothing past U+10FFFF (RFC 3629).
std::size_t utf8_sequence(std::string_view s, std::size_t i);

/// Whether all of `s` is valid UTF-8.
bool is_valid_utf8(std::string_view s);

/// The text of a raw JSON value as a CSV field: strings unescaped, others as written.
std::string json_to_text(std::string_view raw);

}  // namespace orient::io::detail
