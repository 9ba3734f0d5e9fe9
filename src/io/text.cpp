#include "io/text.hpp"

#include "io/fields.hpp"
#include "io/number.hpp"

namespace orient::io {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

class TextReader : public Reader {
 public:
  TextReader(LineInput& in, const InputSpec& spec)
      : in_(in), by_name_(detail::any_names(spec.groups)),
        picker_(by_name_ ? std::vector<ColumnGroup>{} : spec.groups, {}),
        grouped_(!spec.groups.empty()) {}

  bool next(Record& rec) override {
    std::string_view line;
    while (in_.next(line)) {
      rec.clear();
      rec.line = in_.line_number();
      std::size_t at = 0;
      while (at < line.size() && is_space(line[at])) ++at;
      if (at == line.size() || line[at] == '#') continue;
      if (grouped_) return pick(line, at, rec);
      while (at < line.size()) {
        std::size_t end = at;
        while (end < line.size() && !is_space(line[end])) ++end;
        rec.values.push_back(number(line.substr(at, end - at), rec.line, at));
        rec.columns.push_back(at + 1);
        at = end;
        while (at < line.size() && is_space(line[at])) ++at;
      }
      return true;
    }
    return false;
  }

 private:
  double number(std::string_view field, std::size_t line, std::size_t at) const {
    const std::optional<double> v = parse_number(field);
    if (!v) throw InputError({in_.name(), line, at + 1}, not_a_number(field));
    return *v;
  }

  // --columns by position: the picked tokens are values, the others pass through as text.
  bool pick(std::string_view line, std::size_t at, Record& rec) {
    if (by_name_) {
      throw InputError({in_.name(), rec.line, at + 1},
                       "--columns names fields, but text has no field names: give positions (--columns 5-8)");
    }
    tokens_.clear();
    while (at < line.size()) {
      std::size_t end = at;
      while (end < line.size() && !is_space(line[end])) ++end;
      tokens_.push_back({line.substr(at, end - at), at});
      at = end;
      while (at < line.size() && is_space(line[at])) ++at;
    }
    picker_.pick(
        tokens_.size(), rec,
        [&](std::size_t i) {
          rec.values.push_back(number(tokens_[i].text, rec.line, tokens_[i].at));
          rec.columns.push_back(tokens_[i].at + 1);
        },
        [&](std::size_t i) { return Field{"", std::string(tokens_[i].text), Field::Kind::text}; },
        [&](std::size_t p) { beyond(p, tokens_.size(), rec.line); });
    return true;
  }

  [[noreturn]] void beyond(std::size_t position, std::size_t n, std::size_t line) const {
    throw InputError({in_.name(), line, 1}, "--columns names value " + std::to_string(position) +
                                                " but the line has " + std::to_string(n));
  }

  struct Token {
    std::string_view text;
    std::size_t at;
  };
  LineInput& in_;
  bool by_name_;
  detail::PositionPicker picker_;
  bool grouped_;
  std::vector<Token> tokens_;
};

class TextWriter : public Writer {
 public:
  TextWriter(Output& out, int precision) : out_(out), precision_(precision) {}

  void write(const Record& in, std::span<const double> values) override {
    const Layout* l = in.layout != nullptr ? in.layout : (in.groups.empty() ? nullptr : in.groups.front().layout);
    if (l != nullptr && !l->parts.empty()) {
      write_labelled(*l, values);
      return;
    }
    // A positional record's other fields (--columns) stay in place; a named record's are
    // dropped: text has no names to keep them by.
    if (!in.passthrough.empty() && in.layout == nullptr &&
        (in.groups.empty() || in.groups.front().layout == nullptr)) {
      write_in_place(in, values);
      return;
    }
    std::string& b = out_.buffer();
    char line[16 * (kMaxNumber + 1)];  // the line is built here and appended once
    char* p = line;
    for (std::size_t n = 0; n < values.size(); ++n) {
      if (p + kMaxNumber + 1 > line + sizeof line) {
        b.append(line, static_cast<std::size_t>(p - line));
        p = line;
      }
      if (n != 0) *p++ = ' ';
      p = write_number(p, values[n], precision_);
    }
    b.append(line, static_cast<std::size_t>(p - line));
    b += '\n';
    out_.end_record();
  }

 private:
  // --to all: a line a representation, "label: values", a matrix as its rows; records
  // apart by a blank line.
  void write_labelled(const Layout& l, std::span<const double> values) {
    std::string& b = out_.buffer();
    if (records_++ != 0) b += '\n';
    std::size_t at = 0;
    for (const Part& p : l.parts) {
      b += p.label;
      b += ':';
      for (std::size_t n = 0; n < p.count && at + n < values.size(); ++n) {
        b += p.rows != 0 && n % (p.count / p.rows) == 0 ? "\n  " : " ";
        append_number(b, values[at + n], precision_);
      }
      b += '\n';
      at += p.count;
    }
    out_.end_record();
  }

  void write_in_place(const Record& in, std::span<const double> values) {
    for (const Field& f : in.passthrough) {
      text_.push_back(detail::field_text(f));
      if (text_.back().empty() || text_.back().find_first_of(" \t\r\n") != std::string::npos) {
        text_.clear();
        throw RecordRejected("field " + shown(f.text) + " cannot be written as a text token");
      }
    }
    std::string& b = out_.buffer();
    bool first = true;
    std::size_t next = 0;
    for_each_part(
        in, values.size(),
        [&](const Field&) {
          if (!first) b += ' ';
          first = false;
          b += text_[next++];
        },
        [&](const Layout*, std::size_t from, std::size_t count, const Group*) {
          for (std::size_t n = from; n < from + count; ++n) {
            if (!first) b += ' ';
            first = false;
            append_number(b, values[n], precision_);
          }
        });
    b += '\n';
    text_.clear();
    out_.end_record();
  }

  Output& out_;
  int precision_;
  std::vector<std::string> text_;  // the pass-through fields of the record, as text
  std::size_t records_ = 0;        // labelled records written
};

}  // namespace

std::unique_ptr<Reader> make_text_reader(LineInput& in, const InputSpec& spec) {
  return std::make_unique<TextReader>(in, spec);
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

std::string not_a_number(std::string_view field) {
  std::string what = "not a number: " + shown(field);
  // Digits on both sides of a comma, or of a space inside a field: the record was most
  // likely written with decimal commas (0,966 0,259), which orient never guesses.
  const auto digit = [&](std::size_t i) { return i < field.size() && field[i] >= '0' && field[i] <= '9'; };
  for (std::size_t i = 1; i + 1 < field.size(); ++i) {
    if ((field[i] == ',' || field[i] == ' ') && digit(i - 1) && digit(i + 1) &&
        field.find('.') == std::string_view::npos) {
      return what + " (a decimal comma? orient reads numbers with a decimal point only; "
                    "for example tr , . < file, with --delimiter for the fields)";
    }
  }
  return what;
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
