#include "io/text.hpp"

#include "io/number.hpp"

namespace orient::io {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

class TextReader : public Reader {
 public:
  explicit TextReader(LineInput& in) : in_(in) {}

  bool next(Record& rec) override {
    std::string_view line;
    while (in_.next(line)) {
      rec.clear();
      rec.line = in_.line_number();
      std::size_t at = 0;
      while (at < line.size() && is_space(line[at])) ++at;
      if (at == line.size() || line[at] == '#') continue;
      while (at < line.size()) {
        std::size_t end = at;
        while (end < line.size() && !is_space(line[end])) ++end;
        const std::string_view field = line.substr(at, end - at);
        const std::optional<double> v = parse_number(field);
        if (!v) throw InputError({in_.name(), rec.line, at + 1}, "not a number: " + shown(field));
        rec.values.push_back(*v);
        rec.columns.push_back(at + 1);
        at = end;
        while (at < line.size() && is_space(line[at])) ++at;
      }
      return true;
    }
    return false;
  }

 private:
  LineInput& in_;
};

class TextWriter : public Writer {
 public:
  TextWriter(Output& out, int precision) : out_(out), precision_(precision) {}

  void write(const Record&, std::span<const double> values) override {
    std::string& b = out_.buffer();
    char line[16 * (kMaxNumber + 1)];  // the line is built here and appended once
    char* p = line;
    for (std::size_t n = 0; n < values.size(); ++n) {
      if (p + kMaxNumber + 1 > line + sizeof line) {
        b.append(line, p);
        p = line;
      }
      if (n != 0) *p++ = ' ';
      p = write_number(p, values[n], precision_);
    }
    b.append(line, p);
    b += '\n';
    out_.end_record();
  }

 private:
  Output& out_;
  int precision_;
};

}  // namespace

std::unique_ptr<Reader> make_text_reader(LineInput& in) {
  return std::make_unique<TextReader>(in);
}

std::unique_ptr<Writer> make_text_writer(Output& out, int precision) {
  return std::make_unique<TextWriter>(out, precision);
}

std::string shown(std::string_view field) {
  constexpr std::size_t kMaxShown = 40;
  std::string s = "\"";
  for (char c : field.substr(0, kMaxShown)) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      s += '\\';
      s += c;
    } else if (u < 0x20 || u >= 0x7f) {  // binary stays off the terminal
      constexpr char kHex[] = "0123456789abcdef";
      s += "\\x";
      s += kHex[u >> 4];
      s += kHex[u & 15];
    } else {
      s += c;
    }
  }
  if (field.size() > kMaxShown) s += "...";
  return s + "\"";
}

std::string Position::text() const {
  // Appended piece by piece: GCC 12 at -O3 warns falsely (-Wrestrict) on ":" + string.
  std::string s = source;
  if (line == 0) {
    if (column != 0) s.append(": value ").append(std::to_string(column));
    return s;
  }
  s.append(":").append(std::to_string(line));
  if (column != 0) s.append(":").append(std::to_string(column));
  return s;
}

void append_argument(Record& record, const std::string& arg, std::size_t& value_number) {
  std::size_t at = 0;
  while (at <= arg.size()) {
    std::size_t end = arg.find(',', at);
    if (end == std::string::npos) end = arg.size();
    std::string_view field(arg.data() + at, end - at);
    while (!field.empty() && is_space(field.front())) field.remove_prefix(1);
    while (!field.empty() && is_space(field.back())) field.remove_suffix(1);
    if (!field.empty()) {  // "0.75," pasted from a slide leaves an empty piece
      ++value_number;
      const std::optional<double> v = parse_number(field);
      if (!v) throw InputError({"command line", 0, value_number}, "not a number: " + shown(field));
      record.values.push_back(*v);
      record.columns.push_back(value_number);
    }
    at = end + 1;
  }
}

}  // namespace orient::io
