#include "io/format.hpp"

#include <array>
#include <charconv>

#include "io/text.hpp"

namespace orient::io {

// The readers and writers of each format (csv.cpp, json.cpp, text.cpp).
std::unique_ptr<Reader> make_csv_reader(LineInput& in, const InputSpec& spec);
std::unique_ptr<Writer> make_csv_writer(Output& out, int precision, char delimiter, bool header);
std::unique_ptr<Reader> make_jsonl_reader(LineInput& in, const InputSpec& spec);
std::unique_ptr<Reader> make_json_reader(LineInput& in, const InputSpec& spec);
std::unique_ptr<Writer> make_json_writer(Output& out, int precision, bool document);

namespace {
constexpr std::array<std::string_view, 4> kNames = {"csv", "jsonl", "json", "text"};
}

std::optional<Format> parse_format(std::string_view name) {
  for (std::size_t n = 0; n < kNames.size(); ++n) {
    if (kNames[n] == name) return static_cast<Format>(n);
  }
  return std::nullopt;
}

std::span<const std::string_view> format_names() {
  return kNames;
}

std::string_view format_name(Format f) {
  return kNames[static_cast<std::size_t>(f)];
}

Format detect_format(LineInput& in) {
  const int first = in.peek_significant(0);
  if (first == '{') return Format::jsonl;
  if (first == '[') {
    // numpy's print of a matrix or vector: numbers apart by spaces, no commas, maybe over
    // several lines ([[ 0.7071 -0.7071  0.    ]): text, one record a bracketed print.
    const std::string_view line = in.peek_data_line();
    if (line.find(',') == std::string_view::npos && line.find_first_of("0123456789") != std::string_view::npos &&
        line.find_first_of("{\"") == std::string_view::npos) {
      return Format::text;
    }
    const int second = in.peek_significant(1);
    return second == '[' || second == '{' || second == ']' ? Format::json : Format::jsonl;
  }
  if (first < 0) return Format::text;
  const std::string_view line = in.peek_data_line();
  return line.find_first_of(",;\t") != std::string_view::npos ? Format::csv : Format::text;
}

char detect_delimiter(LineInput& in) { return delimiter_of(in.peek_data_line()); }

char delimiter_of(std::string_view line) {
  bool quoted = false, semicolon = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (quoted) continue;
    if (c == '\t') return '\t';
    semicolon = semicolon || c == ';';
  }
  return semicolon ? ';' : ',';
}

std::optional<char> parse_delimiter(std::string_view name) {
  if (name == "tab" || name == "\\t") return '\t';
  if (name == "space" || name == " ") return '\0';
  if (name.size() == 1 && name[0] != '"' && name[0] != '\n' && name[0] != '\r') return name[0];
  return std::nullopt;
}

std::optional<ColumnGroup> parse_column_group(std::string_view text, std::string& error) {
  ColumnGroup g;
  std::size_t at = 0;
  auto position = [](std::string_view t) -> std::size_t {
    std::size_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && end == t.data() + t.size() ? v : 0;
  };
  while (at <= text.size()) {
    std::size_t end = text.find(',', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view item = text.substr(at, end - at);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    at = end + 1;
    if (item.empty()) {
      error = "an empty field";
      return std::nullopt;
    }
    const std::size_t dash = item.find('-', 1);
    const std::size_t from = position(item.substr(0, dash));
    const std::size_t to = dash == std::string_view::npos ? from : position(item.substr(dash + 1));
    const bool numeric = item.front() >= '0' && item.front() <= '9';
    if (numeric && (from == 0 || to == 0)) {
      // (Built by append: GCC 12 at -O3 warns falsely, -Wrestrict, on "'" + string.)
      std::string what(item);
      what.insert(what.begin(), '\'');
      what.append("' is not a 1-based position or range (5, 5-8)");
      error = std::move(what);
      return std::nullopt;
    }
    if (numeric) {
      // A group is one record's values (a rotation, a pose, compose's factors): at most a
      // few hundred. A range of a billion is refused at once, not counted out.
      constexpr std::size_t kMaxGroup = 4096;
      const std::size_t length = (from <= to ? to - from : from - to) + 1;
      if (length > kMaxGroup || g.positions.size() + length > kMaxGroup) {
        error = std::string(1, '\'').append(item).append("' names ").append(std::to_string(length)).append(
            " fields; a group holds at most " + std::to_string(kMaxGroup) + " (one record's values)");
        return std::nullopt;
      }
      for (std::size_t p = from; from <= to ? p <= to : p >= to; from <= to ? ++p : --p) {
        g.positions.push_back(p);
      }
    } else {
      g.names.emplace_back(item);
    }
  }
  if (!g.names.empty() && !g.positions.empty()) {
    error = "names and positions cannot be mixed in one group";
    return std::nullopt;
  }
  return g;
}

std::unique_ptr<Reader> make_reader(Format f, LineInput& in, const InputSpec& spec) {
  switch (f) {
    case Format::csv: return make_csv_reader(in, spec);
    case Format::jsonl: return make_jsonl_reader(in, spec);
    case Format::json: return make_json_reader(in, spec);
    case Format::text: break;
  }
  return make_text_reader(in, spec);
}

std::unique_ptr<Writer> make_writer(Format f, Output& out, int precision, char delimiter, bool header) {
  switch (f) {
    case Format::csv: return make_csv_writer(out, precision, delimiter, header);
    case Format::jsonl: return make_json_writer(out, precision, false);
    case Format::json: return make_json_writer(out, precision, true);
    case Format::text: break;
  }
  return make_text_writer(out, precision);
}

}  // namespace orient::io
