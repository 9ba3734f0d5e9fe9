#include "io/text.hpp"

#include <charconv>
#include <optional>
#include <string_view>

#include "core/constants.hpp"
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

namespace {

// A value of the command line: a number, or degrees (45°, 45deg), or a multiple of pi
// (radians): a sign, then factors joined by * and /, each a number, a number followed by
// pi, or pi. nullopt when it is none of these.
std::optional<double> typed_value(std::string_view t, AngleUnit unit) {
  if (std::optional<double> v = parse_number(t)) return v;
  constexpr std::string_view kDegree = "\xC2\xB0", kPiLetter = "\xCF\x80", kMinus = "\xE2\x88\x92";
  bool degrees = false;
  if (t.ends_with(kDegree)) {
    t.remove_suffix(kDegree.size());
    degrees = true;
  } else if (t.size() > 3 && (t.ends_with("deg") || t.ends_with("DEG"))) {
    t.remove_suffix(3);
    degrees = true;
  }
  if (degrees) {
    const std::optional<double> d = typed_value(t, AngleUnit::degrees);
    if (!d) return std::nullopt;
    return unit == AngleUnit::degrees ? *d : *d * (kPi / 180);
  }
  double sign = 1;
  if (t.starts_with('-')) {
    sign = -1;
    t.remove_prefix(1);
  } else if (t.starts_with('+')) {
    t.remove_prefix(1);
  } else if (t.starts_with(kMinus)) {
    sign = -1;
    t.remove_prefix(kMinus.size());
  }
  double coefficient = sign;
  int pi_power = 0;
  char op = '*';
  while (true) {
    double factor = 1;
    int pis = 0;
    if (!t.empty() && (t[0] == '.' || (t[0] >= '0' && t[0] <= '9'))) {
      const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), factor);
      if (ec != std::errc()) return std::nullopt;
      t.remove_prefix(static_cast<std::size_t>(end - t.data()));
    } else if (!t.starts_with("pi") && !t.starts_with(kPiLetter)) {
      return std::nullopt;
    }
    if (t.starts_with("pi")) {
      t.remove_prefix(2);
      pis = 1;
    } else if (t.starts_with(kPiLetter)) {
      t.remove_prefix(kPiLetter.size());
      pis = 1;
    }
    if (op == '*') {
      coefficient *= factor;
      pi_power += pis;
    } else {
      if (factor == 0) return std::nullopt;
      coefficient /= factor;
      pi_power -= pis;
    }
    if (t.empty()) break;
    if (t[0] != '*' && t[0] != '/') return std::nullopt;
    op = t[0];
    t.remove_prefix(1);
  }
  if (pi_power == 0) return coefficient;
  if (pi_power != 1) return std::nullopt;
  // c pi radians: c 180 degrees, exactly for the round fractions students write.
  return unit == AngleUnit::degrees ? coefficient * 180 : coefficient * kPi;
}

int decimals_of(std::string_view t) {
  const std::size_t point = t.find('.');
  if (point == std::string_view::npos) return 0;
  std::size_t end = point + 1;
  while (end < t.size() && t[end] >= '0' && t[end] <= '9') ++end;
  return static_cast<int>(end - point - 1);
}

}  // namespace

void append_argument(Record& record, const std::string& arg, std::size_t& value_number, AngleUnit unit,
                     std::vector<int>* decimals) {
  auto separator = [](char c) {
    return c == ',' || c == '[' || c == ']' || c == '(' || c == ')' || c == '\n' || c == '\r' || is_space(c);
  };
  std::size_t at = 0;
  while (at < arg.size()) {
    while (at < arg.size() && separator(arg[at])) ++at;  // "0.75," leaves an empty piece
    std::size_t end = at;
    while (end < arg.size() && !separator(arg[end])) ++end;
    if (end == at) break;
    const std::string_view field(arg.data() + at, end - at);
    ++value_number;
    const std::optional<double> v = typed_value(field, unit);
    if (!v) throw InputError({"command line", 0, value_number}, "not a number: " + shown(field));
    record.values.push_back(*v);
    record.columns.push_back(value_number);
    if (decimals != nullptr) decimals->push_back(parse_number(field) ? decimals_of(field) : 0);
    at = end;
  }
}

}  // namespace orient::io
