#include "io/text.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string_view>

#include "core/chars.hpp"
#include "core/constants.hpp"
#include "io/fields.hpp"
#include "io/number.hpp"

namespace orient::io {

namespace {

// A value on the command line that names a file (a path, a data file's extension, or a file
// there is): orient reads files with --input or from standard input.
std::string file_hint(std::string_view arg) {
  std::error_code ignored;
  const bool data_name = arg.find('/') != std::string_view::npos ||
                         std::filesystem::is_regular_file(std::filesystem::path(std::string(arg)), ignored);
  static constexpr std::string_view kExtensions[] = {".csv", ".json", ".jsonl", ".txt", ".tum", ".gltf", ".glb"};
  bool extension = false;
  for (std::string_view e : kExtensions) extension = extension || arg.ends_with(e);
  if (!data_name && !extension) return {};
  return " (a file? give it as --input " + std::string(arg) + ", or on standard input: orient ... < " + std::string(arg) + ")";
}

}  // namespace

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

class TextReader : public Reader {
 public:
  TextReader(LineInput& in, const InputSpec& spec)
      : in_(&in), unit_(spec.unit), keep_time_(spec.keep_time), positional_time_(spec.positional_time),
        by_name_(detail::any_names(spec.groups)),
        picker_(by_name_ ? std::vector<ColumnGroup>{} : spec.groups, {}),
        grouped_(!spec.groups.empty()) {}

  bool next(Record& rec) override {
    if (!read(rec)) return false;
    if (keep_time_) {  // the time's text (InputSpec::keep_time): its token as written
      const std::size_t k = rec.groups.empty() ? positional_time_ : rec.groups.front().first;
      if (k < rec.columns.size()) {
        const std::string_view from = std::string_view(time_line_).substr(rec.columns[k] - 1);
        std::size_t end = 0;
        while (end < from.size() && !is_space(from[end]) && from[end] != ']' && from[end] != ',') ++end;
        rec.time.assign(from.substr(0, end));
      }
    }
    return true;
  }

  std::unique_ptr<Reader> fork(LineInput& in) const override {
    auto r = std::make_unique<TextReader>(*this);
    r->in_ = &in;
    return r;
  }

  // As read() takes lines: a record ends after each line, but a bracketed one ([[ at the
  // start of a line) after the line that closes its brackets, or passes kMaxLine bytes.
  std::size_t record_end(std::string_view bytes) const override {
    if (grouped_ || std::memchr(bytes.data(), '[', bytes.size()) == nullptr) {  // the common block
      const std::size_t nl = bytes.rfind('\n');
      return nl == std::string_view::npos ? 0 : nl + 1;
    }
    std::size_t end = 0, depth = 0;
    LineScan scan(bytes);
    const std::string_view& line = scan.line;
    auto count = [&] {
      for (char c : line) {
        if (c == '[') ++depth;
        if (c == ']' && depth > 0) --depth;
      }
    };
    while (scan.next()) {
      std::size_t first = 0;
      while (first < line.size() && is_space(line[first])) ++first;
      if (!scan.too_long && first < line.size() && line[first] == '[') {
        depth = 0;
        count();
        std::size_t joined = line.size();
        while (depth != 0 && joined <= kMaxLine) {
          if (!scan.next()) return end;  // still open: more bytes decide
          if (scan.too_long) break;       // (the error ends the record; read on after it)
          joined += 1 + line.size();
          count();
        }
      }
      end = scan.at;
    }
    return end;
  }

 private:
  bool read(Record& rec) {
    std::string_view line;
    while (in_->next(line)) {
      rec.clear();
      rec.line = in_->line_number();
      if (keep_time_) time_line_.assign(line);
      std::size_t at = 0;
      while (at < line.size() && is_space(line[at])) ++at;
      if (at == line.size() || line[at] == '#') continue;
      if (grouped_) return pick(line, at, rec);
      if (line[at] == '[') return bracketed(line, rec);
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

  double number(std::string_view field, std::size_t line, std::size_t at) const {
    std::optional<double> v = parse_number(field);
    if (!v) v = parse_value(field, unit_);  // (pi/4, 45deg, sqrt(2)/2)
    if (!v) throw InputError({in_->name(), line, at + 1}, not_a_number(field));
    if (const std::string why = out_of_range(field, *v); !why.empty()) throw InputError({in_->name(), line, at + 1}, why);
    return *v;
  }

  // A matrix or vector as numpy prints it: [[ 0.7071 -0.7071  0.    ] on one line, its
  // other rows on the next, until the brackets close; one record of all its numbers.
  bool bracketed(std::string_view first, Record& rec) {
    joined_.assign(first);
    std::size_t depth = 0, from = 0;
    std::vector<std::size_t> starts = {0};  // where each line begins in joined_
    std::vector<std::size_t> lines = {rec.line};
    for (;;) {
      for (std::size_t i = from; i < joined_.size(); ++i) {
        if (joined_[i] == '[') ++depth;
        if (joined_[i] == ']' && depth > 0) --depth;
      }
      std::string_view more;
      if (depth == 0 || joined_.size() > kMaxLine || !in_->next(more)) break;
      from = joined_.size() + 1;
      joined_ += '\n';
      starts.push_back(from);
      lines.push_back(in_->line_number());
      joined_.append(more);
    }
    if (depth != 0) {
      throw InputError({in_->name(), rec.line, 1}, "a bracketed record ([[ ... ]) is not closed before the end of the input");
    }
    std::size_t at = 0;
    const auto separator = [](char c) { return c == '[' || c == ']' || c == ',' || c == '\n' || is_space(c); };
    while (at < joined_.size()) {
      while (at < joined_.size() && separator(joined_[at])) ++at;
      std::size_t end = at;
      while (end < joined_.size() && !separator(joined_[end])) ++end;
      if (end == at) break;
      std::size_t k = starts.size() - 1;  // (the line of this number, for messages)
      while (starts[k] > at) --k;
      rec.values.push_back(number(std::string_view(joined_).substr(at, end - at), lines[k], at - starts[k]));
      rec.columns.push_back(at - starts[k] + 1);
      at = end;
    }
    return true;
  }

  // --columns by position: the picked tokens are values, the others pass through as text.
  bool pick(std::string_view line, std::size_t at, Record& rec) {
    if (by_name_) {
      throw InputError({in_->name(), rec.line, at + 1},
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
    throw InputError({in_->name(), line, 1}, "--columns names value " + std::to_string(position) +
                                                " but the line has " + std::to_string(n));
  }

  struct Token {
    std::string_view text;
    std::size_t at;
  };
  LineInput* in_;
  AngleUnit unit_;
  bool keep_time_;
  std::size_t positional_time_;
  std::string time_line_;  // the record's line, for its time's text
  bool by_name_;
  detail::PositionPicker picker_;
  bool grouped_;
  std::vector<Token> tokens_;
  std::string joined_;  // a bracketed record's lines
};

class TextWriter : public Writer {
 public:
  TextWriter(Output& out, int precision) : out_(&out), precision_(precision) {}
  std::unique_ptr<Writer> fork(Output& out) const override {
    auto w = std::make_unique<TextWriter>(*this);
    w->out_ = &out;
    return w;
  }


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
    char* p = write_numbers(out_->room(values.size() * (kMaxNumber + 1) + 1), values, ' ', precision_);
    *p++ = '\n';
    out_->commit(p);
    out_->end_record();
  }

 private:
  // --to all: a line a representation, "label: values", a matrix as its rows; records
  // apart by a blank line.
  void write_labelled(const Layout& l, std::span<const double> values) {
    std::string& b = out_->buffer();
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
    out_->end_record();
  }

  void write_in_place(const Record& in, std::span<const double> values) {
    for (const Field& f : in.passthrough) {
      text_.push_back(detail::field_text(f));
      if (text_.back().empty() || text_.back().find_first_of(" \t\r\n") != std::string::npos) {
        text_.clear();
        throw RecordRejected("field " + shown(f.text) + " cannot be written as a text token");
      }
    }
    std::string& b = out_->buffer();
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
    out_->end_record();
  }

  Output* out_;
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
  const std::string_view part = field.substr(0, kMaxShown);
  for (std::size_t i = 0; i < part.size(); ++i) {
    const char c = part[i];
    const auto u = static_cast<unsigned char>(c);
    const std::size_t sequence = u >= 0x80 ? detail::utf8_sequence(part, i) : 0;
    if (sequence > 1) {  // a character (45°): as it is; bytes of no character in hex
      s.append(part.substr(i, sequence));
      i += sequence - 1;
    } else if (c == '"' || c == '\\') {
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

bool starts_with_word(std::string_view t, std::string_view word) {  // (case ignored)
  if (t.size() < word.size()) return false;
  for (std::size_t k = 0; k < word.size(); ++k) {
    if (std::tolower(static_cast<unsigned char>(t[k])) != word[k]) return false;
  }
  return true;
}

}  // namespace

std::optional<double> parse_value(std::string_view t, AngleUnit unit) {
  if (std::optional<double> v = parse_number(t)) return v;
  constexpr std::string_view kDegree = "\xC2\xB0", kPiLetter = "\xCF\x80", kMinus = "\xE2\x88\x92",
                             kRoot = "\xE2\x88\x9A";
  // A unit after the value, with or without spaces: 45°, 45 deg, 1.5rad. One at most.
  enum class Unit { none, degrees, radians } written = Unit::none;
  const auto unit_at_end = [&](std::string_view word, Unit u) {
    if (t.size() <= word.size()) return false;
    const std::string_view end = t.substr(t.size() - word.size());
    for (std::size_t k = 0; k < word.size(); ++k) {
      if (std::tolower(static_cast<unsigned char>(end[k])) != static_cast<unsigned char>(word[k])) return false;
    }
    t.remove_suffix(word.size());
    while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
    written = u;
    return true;
  };
  if (!unit_at_end(kDegree, Unit::degrees) && !unit_at_end("deg", Unit::degrees)) unit_at_end("rad", Unit::radians);
  if (t.empty()) return std::nullopt;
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
  // Factors joined by * and /: numbers, pi, and one square root, sqrt(N) or √N.
  double coefficient = sign;
  int pi_power = 0, roots = 0;
  char op = '*';
  const auto number = [&](double& out) {
    if (t.empty() || !(t[0] == '.' || (t[0] >= '0' && t[0] <= '9'))) return false;
    const auto [end, ec] = chars::parse(t.data(), t.data() + t.size(), out);
    if (ec != std::errc()) return false;
    t.remove_prefix(static_cast<std::size_t>(end - t.data()));
    return true;
  };
  for (;;) {
    double factor = 1;
    int pis = 0;
    if (starts_with_word(t, "sqrt(") || t.starts_with(kRoot)) {  // one root of a number
      const bool call = t[0] == 's' || t[0] == 'S';
      t.remove_prefix(call ? 5 : kRoot.size());
      const bool paren = !call && t.starts_with('(');
      if (paren) t.remove_prefix(1);
      double radicand = 0;
      if (!number(radicand) || radicand < 0 || ++roots > 1) return std::nullopt;
      if (call || paren) {
        if (!t.starts_with(')')) return std::nullopt;
        t.remove_prefix(1);
      }
      factor = std::sqrt(radicand);
    } else if (!number(factor) && !t.starts_with("pi") && !t.starts_with(kPiLetter)) {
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
  if (pi_power != 0 && pi_power != 1) return std::nullopt;
  if (pi_power == 1 && written == Unit::degrees) return std::nullopt;  // (pi degrees: no)
  if (pi_power == 1 || written == Unit::radians) {  // radians: c pi is c 180 degrees, exactly
    if (unit == AngleUnit::radians) return pi_power == 1 ? coefficient * kPi : coefficient;
    return pi_power == 1 ? coefficient * 180 : coefficient * (180 / kPi);
  }
  if (written == Unit::degrees && unit == AngleUnit::radians) return coefficient * (kPi / 180);
  return coefficient;
}

namespace {

int decimals_of(std::string_view t) {
  const std::size_t point = t.find('.');
  if (point == std::string_view::npos) return 0;
  std::size_t end = point + 1;
  while (end < t.size() && t[end] >= '0' && t[end] <= '9') ++end;
  return static_cast<int>(end - point - 1);
}

}  // namespace

std::string out_of_range(std::string_view field, double v) {
  if (!std::isinf(v) || field.find_first_of("0123456789") == std::string_view::npos) return {};
  return "too large for a double: " + shown(field);
}

std::vector<std::string> join_units(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const std::string& a : args) {
    std::string lower = a;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!out.empty() && (lower == "deg" || lower == "rad" || a == "\xC2\xB0")) {
      out.back() += " " + a;
    } else {
      out.push_back(a);
    }
  }
  return out;
}

void append_argument(Record& record, const std::string& arg, std::size_t& value_number, AngleUnit unit,
                     std::vector<int>* decimals) {
  auto separator = [](char c) {
    return c == ',' || c == '[' || c == ']' || c == '(' || c == ')' || c == '\n' || c == '\r' || is_space(c);
  };
  std::size_t at = 0;
  std::string_view previous;  // the value before, for a unit written apart from it
  while (at < arg.size()) {
    while (at < arg.size() && separator(arg[at])) ++at;  // "0.75," leaves an empty piece
    std::size_t end = at;
    for (; end < arg.size(); ++end) {
      // sqrt(2) and √(2) keep their parentheses (which elsewhere separate: (1, 0, 0)).
      const std::string_view before(arg.data() + at, end - at);
      if (arg[end] == '(' && (before.ends_with("sqrt") || before.ends_with("\xE2\x88\x9A"))) {
        const std::size_t close = arg.find(')', end);
        if (close != std::string::npos) {
          end = close;
          continue;
        }
      }
      if (separator(arg[end])) break;
    }
    if (end == at) break;
    std::string_view field(arg.data() + at, end - at);
    // A unit on its own ("45 deg" in one argument) is the unit of the value before it.
    if (!previous.empty() && (field == "\xC2\xB0" || field == "deg" || field == "rad")) {
      const std::string joined = std::string(previous) + std::string(field);
      const std::optional<double> v = parse_value(joined, unit);
      if (!v) throw InputError({"command line", 0, value_number}, "not a number: " + shown(std::string(previous) + " " + std::string(field)));
      record.values.back() = *v;
      if (decimals != nullptr) decimals->back() = 0;
      previous = {};
      at = end;
      continue;
    }
    ++value_number;
    const std::optional<double> v = parse_value(field, unit);
    if (!v) throw InputError({"command line", 0, value_number}, "not a number: " + shown(field) + file_hint(arg));
    if (const std::string why = out_of_range(field, *v); !why.empty()) throw InputError({"command line", 0, value_number}, why);
    record.values.push_back(*v);
    record.columns.push_back(value_number);
    if (decimals != nullptr) decimals->push_back(parse_number(field) ? decimals_of(field) : 0);
    previous = field;
    at = end;
  }
}

}  // namespace orient::io
