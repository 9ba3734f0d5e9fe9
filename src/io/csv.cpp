// CSV (RFC 4180): comma-separated fields, "quoted" when they hold commas, quotes ("") or
// line breaks, CRLF or LF line ends, blank lines skipped. A first row with a field that is
// not a number is a header naming the fields.
#include <algorithm>
#include <charconv>
#include <cstring>

#include "io/fields.hpp"
#include "io/number.hpp"
#include "io/text.hpp"

namespace orient::io {

namespace {

struct RawField {
  std::string_view raw;  // as in the input, quotes included
  std::size_t column;    // 1-based byte column
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Splits one complete record (quotes balanced) into raw fields.
void split(std::string_view text, bool has_quotes, std::vector<RawField>& out) {
  out.clear();
  std::size_t at = 0;
  if (!has_quotes) {  // the common case: one pass, no quote state
    std::size_t start = 0;
    for (; at < text.size(); ++at) {
      if (text[at] == ',') {
        out.push_back({text.substr(start, at - start), start + 1});
        start = at + 1;
      }
    }
    out.push_back({text.substr(start), start + 1});
    return;
  }
  for (;;) {
    const std::size_t start = at;
    bool quoted = false;
    while (at < text.size() && (quoted || text[at] != ',')) {
      if (text[at] == '"') quoted = !quoted;
      ++at;
    }
    out.push_back({text.substr(start, at - start), start + 1});
    if (at == text.size()) return;
    ++at;  // the comma
  }
}

class CsvReader : public Reader {
 public:
  CsvReader(LineInput& in, const InputSpec& spec) : in_(in), spec_(spec) {}

  bool next(Record& rec) override {
    if (fatal_) return false;
    std::string_view text;
    if (!read_line(text)) return false;
    if (!started_) {
      started_ = true;
      complete(text);
      split(text, has_quotes_, fields_);
      if (is_header()) {
        read_header(rec.line = in_.line_number());
        if (!read_line(text)) return false;
      }
    }
    rec.clear();
    rec.line = line_;
    if (fast(text, rec)) return true;
    rec.clear();
    complete(text);
    split(text, has_quotes_, fields_);
    if (layout_ == nullptr) return positional(rec);
    return named(rec);
  }

 private:
  // The common record: every field a plain number (no quotes, no '+'), read straight
  // through with from_chars. Anything else returns false for the general path, which
  // also makes the error messages.
  bool fast(std::string_view text, Record& rec) {
    const char* const begin = text.data();
    const char* const end = begin + text.size();
    const bool named = layout_ != nullptr;
    std::vector<double>& values = named ? numbers_ : rec.values;
    std::vector<std::size_t>& columns = named ? starts_ : rec.columns;
    values.clear();
    columns.clear();
    ends_.clear();
    for (const char* p = begin;;) {
      while (p < end && (*p == ' ' || *p == '\t')) ++p;
      double v = 0;
      const auto [q, ec] = std::from_chars(p, end, v);
      if (ec != std::errc()) return false;
      values.push_back(v);
      columns.push_back(static_cast<std::size_t>(p - begin) + 1);
      p = q;
      while (p < end && (*p == ' ' || *p == '\t')) ++p;
      if (named) ends_.push_back(static_cast<std::size_t>(p - begin));
      if (p == end) break;
      if (*p != ',') return false;
      ++p;
    }
    if (!named) return true;
    if (numbers_.size() != header_.size()) return false;
    rec.layout = layout_;
    for (std::size_t f : field_of_slot_) {
      rec.values.push_back(numbers_[f]);
      rec.columns.push_back(starts_[f]);
    }
    pass_through(rec, [&](std::size_t f) {
      const std::size_t from = starts_[f] - 1;
      return text.substr(from, ends_[f] - from);
    });
    return true;
  }

  // The fields that are not values, in order, and where the values go among them.
  template <class RawText>
  void pass_through(Record& rec, RawText raw) const {
    bool placed = false;
    for (std::size_t f = 0; f < header_.size(); ++f) {
      if (slot_of_field_[f] >= 0) {
        if (!placed) rec.values_at = rec.passthrough.size();
        placed = true;
        continue;
      }
      rec.passthrough.push_back({header_[f], std::string(raw(f)), Field::Kind::csv});
    }
  }

  // The next line that is not blank.
  bool read_line(std::string_view& text) {
    do {
      if (!in_.next(text)) return false;
    } while (trim(text).empty());
    line_ = in_.line_number();
    return true;
  }

  // Makes `text` a whole record: a quoted field may continue on the following lines.
  void complete(std::string_view& text) {
    const std::string_view line = text;
    has_quotes_ = std::memchr(line.data(), '"', line.size()) != nullptr;
    if (!has_quotes_ || std::count(line.begin(), line.end(), '"') % 2 == 0) return;
    std::string_view more;
    joined_.assign(line);
    while (std::count(joined_.begin(), joined_.end(), '"') % 2 != 0) {
      if (!in_.next(more)) throw InputError({in_.name(), line_, 0}, "unterminated quoted field");
      joined_ += '\n';
      joined_.append(more);
      if (joined_.size() > kMaxLine) {
        throw InputError({in_.name(), line_, 0}, "quoted field longer than " +
                                                     std::to_string(kMaxLine) + " bytes");
      }
    }
    text = joined_;
  }

  std::string value_text(const RawField& f) const {
    const std::string_view t = trim(f.raw);
    return t.starts_with('"') ? std::string(trim(detail::csv_unquote(t))) : std::string(t);
  }

  bool is_header() const {
    for (const RawField& f : fields_) {
      if (!parse_number(value_text(f))) return true;
    }
    return false;
  }

  void read_header(std::size_t line) {
    header_.clear();
    for (const RawField& f : fields_) header_.push_back(value_text(f));
    auto index = [this](const std::string& name) {
      return static_cast<std::size_t>(std::find(header_.begin(), header_.end(), name) -
                                      header_.begin());
    };
    layout_ = detail::find_flat_layout(spec_, [&](const std::string& n) {
      return index(n) < header_.size();
    });
    if (layout_ == nullptr) {
      fatal_ = true;
      std::string have;
      for (const std::string& h : header_) have += (have.empty() ? "" : ",") + h;
      throw InputError({in_.name(), line, 0}, "the header names no rotation fields: expected " +
                                                  detail::expected_names(spec_) +
                                                  " (or --columns); found " + have);
    }
    slot_of_field_.assign(header_.size(), -1);
    field_of_slot_.clear();
    for (const std::string& name : layout_->in) {
      const std::size_t f = index(name);
      slot_of_field_[f] = static_cast<int>(field_of_slot_.size());
      field_of_slot_.push_back(f);
    }
  }

  double number(const RawField& f) const {
    const std::string_view t = trim(f.raw);
    const std::optional<double> v =
        t.starts_with('"') ? parse_number(value_text(f)) : parse_number(t);
    if (!v) throw InputError({in_.name(), line_, f.column}, "not a number: " + shown(value_text(f)));
    return *v;
  }

  bool positional(Record& rec) {
    for (const RawField& f : fields_) {
      rec.values.push_back(number(f));
      rec.columns.push_back(f.column);
    }
    return true;
  }

  bool named(Record& rec) {
    if (fields_.size() != header_.size()) {
      throw InputError({in_.name(), line_, 0},
                       "expected " + std::to_string(header_.size()) +
                           " fields as the header names, found " + std::to_string(fields_.size()));
    }
    rec.layout = layout_;
    for (std::size_t s = 0; s < field_of_slot_.size(); ++s) {
      const RawField& f = fields_[field_of_slot_[s]];
      rec.values.push_back(number(f));
      rec.columns.push_back(f.column);
    }
    pass_through(rec, [&](std::size_t f) { return fields_[f].raw; });
    return true;
  }

  LineInput& in_;
  const InputSpec& spec_;
  bool started_ = false;
  bool fatal_ = false;
  bool has_quotes_ = false;  // of the record last read
  std::size_t line_ = 0;
  std::string joined_;
  std::vector<RawField> fields_;
  std::vector<double> numbers_;     // fast path, named records: every field's number
  std::vector<std::size_t> starts_, ends_;  // ... and where each field starts and ends
  std::vector<std::string> header_;
  const Layout* layout_ = nullptr;
  std::vector<int> slot_of_field_;          // -1: pass-through
  std::vector<std::size_t> field_of_slot_;  // the field of each value, in the layout's order
};

class CsvWriter : public Writer {
 public:
  CsvWriter(Output& out, int precision) : out_(out), precision_(precision) {}

  void write(const Record& in, std::span<const double> values) override {
    std::string& b = out_.buffer();
    if (in.layout == nullptr && in.passthrough.empty() && values.size() <= 16) {
      char line[16 * (kMaxNumber + 1)];  // the common record, built here, appended once
      char* p = line;
      for (std::size_t n = 0; n < values.size(); ++n) {
        if (n != 0) *p++ = ',';
        p = write_number(p, values[n], precision_);
      }
      *p++ = '\n';
      b.append(line, p);
      header_done_ = true;
      out_.end_record();
      return;
    }
    if (!header_done_) {  // a header exactly when the input named its fields
      header_done_ = true;
      if (in.layout != nullptr) {
        row(in, [&](const Field& f) { detail::append_csv_field(b, f.name); },
            [&](std::size_t n) { detail::append_csv_field(b, in.layout->out[n]); },
            in.layout->out.size());
      }
    }
    row(in,
        [&](const Field& f) {
          if (f.kind == Field::Kind::csv) {
            b.append(f.text);
          } else {
            detail::append_csv_field(b, detail::json_to_text(f.text));
          }
        },
        [&](std::size_t n) {
          char buf[kMaxNumber];
          b.append(buf, write_number(buf, values[n], precision_));
        },
        values.size());
    out_.end_record();
  }

 private:
  // One line: pass-through fields in place, the values where the rotation was.
  template <class F, class V>
  void row(const Record& in, F field, V value, std::size_t count) {
    std::string& b = out_.buffer();
    bool first = true;
    auto sep = [&] {
      if (!first) b += ',';
      first = false;
    };
    for (std::size_t i = 0; i <= in.passthrough.size(); ++i) {
      if (i == in.values_at) {
        for (std::size_t n = 0; n < count; ++n) {
          sep();
          value(n);
        }
      }
      if (i == in.passthrough.size()) break;
      sep();
      field(in.passthrough[i]);
    }
    b += '\n';
  }

  Output& out_;
  int precision_;
  bool header_done_ = false;
};

}  // namespace

std::unique_ptr<Reader> make_csv_reader(LineInput& in, const InputSpec& spec) {
  return std::make_unique<CsvReader>(in, spec);
}

std::unique_ptr<Writer> make_csv_writer(Output& out, int precision) {
  return std::make_unique<CsvWriter>(out, precision);
}

}  // namespace orient::io
