#include "io/format.hpp"

#include <array>

#include "io/text.hpp"

namespace orient::io {

// The readers and writers of each format (csv.cpp, json.cpp, text.cpp).
std::unique_ptr<Reader> make_csv_reader(LineInput& in, const InputSpec& spec);
std::unique_ptr<Writer> make_csv_writer(Output& out, int precision);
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

std::string_view format_name(Format f) {
  return kNames[static_cast<std::size_t>(f)];
}

Format detect_format(LineInput& in) {
  const int first = in.peek_significant(0);
  if (first == '{') return Format::jsonl;
  if (first == '[') {
    const int second = in.peek_significant(1);
    return second == '[' || second == '{' || second == ']' ? Format::json : Format::jsonl;
  }
  if (first < 0) return Format::text;
  return in.first_line_contains(',') ? Format::csv : Format::text;
}

std::unique_ptr<Reader> make_reader(Format f, LineInput& in, const InputSpec& spec) {
  switch (f) {
    case Format::csv: return make_csv_reader(in, spec);
    case Format::jsonl: return make_jsonl_reader(in, spec);
    case Format::json: return make_json_reader(in, spec);
    case Format::text: break;
  }
  return make_text_reader(in);
}

std::unique_ptr<Writer> make_writer(Format f, Output& out, int precision) {
  switch (f) {
    case Format::csv: return make_csv_writer(out, precision);
    case Format::jsonl: return make_json_writer(out, precision, false);
    case Format::json: return make_json_writer(out, precision, true);
    case Format::text: break;
  }
  return make_text_writer(out, precision);
}

}  // namespace orient::io
