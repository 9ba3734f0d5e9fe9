// CSV (RFC 4180): comma-separated fields, "quoted" when they hold commas, quotes ("") or
// line breaks, CRLF or LF line ends, blank lines skipped. A first row with a field that is
// not a number is a header naming the fields.
#include <algorithm>
#include <charconv>
#include <cstring>
#include <deque>
#include <optional>

#include "core/chars.hpp"
#include "io/fields.hpp"
#include "io/number.hpp"
#include "io/text.hpp"

namespace orient::io {

namespace {

struct RawField {
  std::string_view raw;  // as in the input, quotes included
  std::size_t column;    // 1-based byte column
};

using detail::trim;

// Splits one complete record (quotes balanced) into raw fields.
void split(std::string_view text, bool has_quotes, char delimiter, std::vector<RawField>& out) {
  out.clear();
  std::size_t at = 0;
  if (!has_quotes) {  // the common case: one pass, no quote state
    std::size_t start = 0;
    for (; at < text.size(); ++at) {
      if (text[at] == delimiter) {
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
    while (at < text.size() && (quoted || text[at] != delimiter)) {
      if (text[at] == '"') quoted = !quoted;
      ++at;
    }
    out.push_back({text.substr(start, at - start), start + 1});
    if (at == text.size()) return;
    ++at;  // the delimiter
  }
}

// Checks the quoting of a record as it grows line by line (RFC 4180): a field is either
// unquoted, without any quote in it, or wholly quoted, with "" for a quote, and only spaces
// may stand between its closing quote and the next comma. Each byte is looked at once,
// however many lines a quoted field spans.
class QuoteCheck {
 public:
  enum class Result { complete, open, malformed };
  explicit QuoteCheck(char delimiter) : d_(delimiter) {}

  /// Feeds `text` (a line, or "\n" and the next line of a quoted field). On malformed,
  /// at() is the 0-based offset in `text` of the offending byte and what() says why.
  Result feed(std::string_view text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      const char c = text[i];
      const bool pad = c == ' ' || c == '\t';
      switch (state_) {
        case State::field_start:
          if (c == '"') {
            state_ = State::quoted;
            opened_ = i;
          } else if (c != d_ && !pad) {
            state_ = State::unquoted;
          }
          break;
        case State::unquoted:
          if (c == d_) state_ = State::field_start;
          if (c == '"') return malformed(i, "a quote inside an unquoted field");
          break;
        case State::quoted:
          if (c == '"') state_ = State::closing;
          break;
        case State::closing:  // a quote in a quoted field: "" or the end of the field
          if (c == '"') {
            state_ = State::quoted;
          } else if (c == d_) {
            state_ = State::field_start;
          } else if (pad) {
            state_ = State::after;
          } else {
            return malformed(i, "text after the closing quote of a field");
          }
          break;
        case State::after:
          if (c == d_) {
            state_ = State::field_start;
          } else if (!pad) {
            return malformed(i, "text after the closing quote of a field");
          }
          break;
      }
    }
    return state_ == State::quoted ? Result::open : Result::complete;
  }
  void reset() { state_ = State::field_start; }
  std::size_t at() const { return at_; }
  std::size_t opened() const { return opened_; }  // offset of the quote left open
  const char* what() const { return what_; }

 private:
  enum class State { field_start, unquoted, quoted, closing, after };
  Result malformed(std::size_t at, const char* what) {
    at_ = at;
    what_ = what;
    return Result::malformed;
  }
  char d_;
  State state_ = State::field_start;
  std::size_t at_ = 0, opened_ = 0;
  const char* what_ = "";
};

class CsvReader : public Reader {
 public:
  CsvReader(LineInput& in, const InputSpec& spec)
      : in_(&in), spec_(spec), d_(spec.delimiter), grouped_(!spec.groups.empty()),
        check_(spec.delimiter) {
    if (spec.header.empty()) return;
    // --header: the names of a headerless input (a chunk of a file), read as its first
    // line would be. What is wrong with them is the option's fault, not a line's.
    QuoteCheck quotes(d_);
    if (quotes.feed(spec.header) != QuoteCheck::Result::complete) {
      throw NameError(std::string("--header ").append(spec.header).append(": its quotes are not those of a CSV line"));
    }
    std::vector<RawField> names;
    split(spec.header, spec.header.find('"') != std::string::npos, d_, names);
    try {
      read_header(names, 0);
    } catch (const InputError& e) {
      throw NameError(std::string("--header ").append(spec.header).append(": ").append(e.what()));
    }
  }

  bool next(Record& rec) override {
    if (fatal_) return false;
    std::string_view text;
    if (!read_line(text)) return false;
    if (!started_ && !start(text, rec)) return false;
    rec.clear();
    rec.line = line_;
    read(text, rec);
    if (spec_.keep_time) keep_time(text, rec);
    return true;
  }

  std::unique_ptr<Reader> fork(LineInput& in) const override {
    if (!started_ || fatal_ || !replay_.empty()) return nullptr;
    auto r = std::make_unique<CsvReader>(*this);
    r->in_ = &in;
    return r;
  }

 private:
  // The first line: the header given (--header) skipped, or a header line (or a header
  // written as the comment before it) read; false when no record follows. (Out of line:
  // once per input.)
  [[gnu::noinline]] bool start(std::string_view& text, Record& rec) {
    started_ = true;
    if (!spec_.header.empty()) {  // the chunk that has the header line itself
      return text != spec_.header || read_line(text);
    }
    complete(text);
    split(text, has_quotes_, d_, fields_);
    if (is_header(fields_)) {
      read_header(fields_, rec.line = line_);
      if (!read_line(text)) return false;
    } else if (!comment_.empty()) {
      // A header written as a comment (EuRoC: "#timestamp [ns],p_RS_R_x [m],..."): the
      // comment just before the first row, when it names as many fields.
      std::vector<RawField> names;
      split(comment_, comment_.find('"') != std::string::npos, d_, names);
      if (names.size() == fields_.size() && names.size() > 1 && is_header(names)) {
        read_header(names, comment_line_);
        // The output header is a comment too, as the tools that write one read it (evo
        // skips the # line of a EuRoC file, and reads the line without it as numbers): the
        // first field's name gets the #, a pass-through's or a value's kept by name (a time).
        if (!grouped_ && slot_of_field_[0] < 0) {
          header_[0].insert(0, "#");
        } else if (!grouped_ && layout_ != nullptr) {
          const auto kept = std::find(layout_->out.begin(), layout_->out.end(), header_[0]);
          if (kept != layout_->out.end()) {
            if (layout_ != &matched_) matched_ = *layout_;
            matched_.out[static_cast<std::size_t>(kept - layout_->out.begin())].insert(0, "#");
            layout_ = &matched_;
          }
        }
      }
    }
    return true;
  }

 public:
  // As read_line() and complete() take lines: a record ends after a line without quotes
  // or with its quotes closed, after a malformed one, or after the line that closes a
  // quoted field spanning lines; a spanning field that turns out malformed or too long
  // gives its lines back, so the record after it starts on the line after its first. A
  // block ends only where the reader has read no further (`seen`): the lines given back
  // are cut through only once it has read on past them.
  std::size_t record_end(std::string_view bytes) const override {
    if (std::memchr(bytes.data(), '"', bytes.size()) == nullptr) {  // the common block
      const std::size_t nl = bytes.rfind('\n');
      return nl == std::string_view::npos ? 0 : nl + 1;
    }
    std::size_t end = 0, seen = 0;
    LineScan scan(bytes);
    auto next = [&] {
      if (!scan.next()) return false;
      seen = std::max(seen, scan.at);
      return true;
    };
    const std::string_view& line = scan.line;
    while (next()) {
      const std::size_t after_first = scan.at;
      const std::string_view t = trim(line);
      if (!(t.empty() || t.front() == '#' || line.find('"') == std::string_view::npos || scan.too_long)) {
        QuoteCheck check(d_);
        QuoteCheck::Result r = check.feed(line);
        std::size_t joined = line.size();
        while (r == QuoteCheck::Result::open) {
          if (!next()) return end;  // still open: more bytes decide
          if (scan.too_long) break;  // (the error ends the record; read on after it)
          joined += 1 + line.size();
          if (joined > kMaxLine) {
            r = QuoteCheck::Result::malformed;
            break;
          }
          r = check.feed("\n");
          if (r == QuoteCheck::Result::open) r = check.feed(line);
        }
        if (r == QuoteCheck::Result::malformed) scan.at = after_first;  // the lines after it given back
      }
      if (scan.at >= seen) end = scan.at;
    }
    return end;
  }

 private:
  void read(std::string_view& text, Record& rec) {
    if (grouped_) {
      grouped(text, rec);
      return;
    }
    if (fast(text, rec)) return;
    general(text, rec);
  }
  // read() of a record that is not all plain numbers: fields split as RFC 4180 has them.
  [[gnu::noinline]] void general(std::string_view& text, Record& rec) {
    rec.clear();
    rec.line = line_;
    complete(text);
    split(text, has_quotes_, d_, fields_);
    if (layout_ == nullptr) {
      positional(rec);
    } else {
      named(rec);
    }
  }

  // The time's text (InputSpec::keep_time): the field at the time value's column.
  void keep_time(std::string_view text, Record& rec) const {
    const std::size_t k = layout_ != nullptr ? 0 : !rec.groups.empty() ? rec.groups.front().first : spec_.positional_time;
    if (k >= rec.columns.size()) return;
    std::size_t at = rec.columns[k] - 1, end = at;
    while (end < text.size() && text[end] != d_) ++end;
    rec.time.assign(trim(detail::csv_unquote(trim(text.substr(at, end - at)))));
  }
  // The common record: every field a plain number (no quotes, no '+'), read straight
  // through with from_chars. Anything else returns false for the general path, which
  // also makes the error messages.
  bool fast(std::string_view text, Record& rec) {
    // Positional, or every field a value in the layout's order (alpha,beta,gamma): the
    // fields straight into rec (cleared by next()).
    if (layout_ == nullptr || in_order_) {
      if (!fast_fields(text, rec.values, rec.columns, nullptr)) return false;
      if (layout_ == nullptr) return true;
      rec.layout = layout_;
      return rec.values.size() == header_.size();
    }
    numbers_.clear();
    starts_.clear();
    ends_.clear();
    if (!fast_fields(text, numbers_, starts_, &ends_) || numbers_.size() != header_.size()) return false;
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
  // The values of `text`'s fields and their columns, and with `ends` where each field
  // ends; false when a field is not a plain number. (Inline twice: with and without ends.)
  [[gnu::always_inline]] bool fast_fields(std::string_view text, std::vector<double>& values,
                                          std::vector<std::size_t>& columns, std::vector<std::size_t>* ends) const {
    const char* const begin = text.data();
    const char* const end = begin + text.size();
    const char d = d_;
    const char tab_pad = d == '\t' ? ' ' : '\t';  // a tab pads a field unless it delimits
    // Padding is rare: one test of a byte above ' ' (a digit, '-', the delimiter) skips the
    // loop for the common field.
    auto pad = [&](const char* p) {
      if (p < end && static_cast<unsigned char>(*p) <= ' ') {
        while (p < end && (*p == ' ' || *p == tab_pad)) ++p;
      }
      return p;
    };
    for (const char* p = begin;;) {
      p = pad(p);
      double v = 0;
      const auto [q, ec] = chars::parse(p, end, v);
      if (ec != std::errc()) return false;
      values.push_back(v);
      columns.push_back(static_cast<std::size_t>(p - begin) + 1);
      p = pad(q);
      if (ends != nullptr) ends->push_back(static_cast<std::size_t>(p - begin));
      if (p == end) return true;
      if (*p != d) return false;
      ++p;
    }
  }

  // --columns: each group's fields are values, the others pass through, in every row.
  bool grouped(std::string_view& text, Record& rec) {
    if (!picker_) start_groups(nullptr);
    complete(text);
    split(text, has_quotes_, d_, fields_);
    if (!header_.empty() && fields_.size() != header_.size()) {
      throw InputError({in_->name(), line_, 1},
                       "expected " + std::to_string(header_.size()) +
                           " fields as the header names, found " + std::to_string(fields_.size()));
    }
    picker_->pick(
        fields_.size(), rec,
        [&](std::size_t i) {
          rec.values.push_back(number(fields_[i]));
          rec.columns.push_back(fields_[i].column);
        },
        [&](std::size_t i) {
          return Field{header_.empty() ? std::string() : header_[i], std::string(fields_[i].raw),
                       Field::Kind::csv};
        },
        [&](std::size_t p) {
          throw InputError({in_->name(), line_, 1}, "--columns names field " + std::to_string(p) +
                                                       " but the row has " +
                                                       std::to_string(fields_.size()));
        });
    return true;
  }

  // The groups by position: names resolved through the header (nullptr: there is none),
  // and under a header, each group's output names, from its input names.
  void start_groups(const std::vector<std::string>* header) {
    std::vector<ColumnGroup> groups = spec_.groups;
    std::vector<const Layout*> layouts;
    for (ColumnGroup& g : groups) {
      if (!g.names.empty() && header == nullptr) {
        fatal_ = true;
        throw InputError({in_->name(), line_, 1},
                         "--columns names fields, but the CSV has no header: give positions "
                         "(--columns 1-4)");
      }
      for (const std::string& name : g.names) {
        const auto it = std::find(header->begin(), header->end(), name);
        if (it == header->end()) {
          fatal_ = true;
          throw InputError({in_->name(), line_, 1}, "--columns names " + name +
                                                       ", which the header does not: found " +
                                                       joined(*header));
        }
        g.positions.push_back(static_cast<std::size_t>(it - header->begin()) + 1);
      }
      if (header == nullptr) continue;
      std::vector<std::string> input;
      for (std::size_t p : g.positions) {
        if (p > header->size()) {
          fatal_ = true;
          throw InputError({in_->name(), line_, 1}, "--columns names field " + std::to_string(p) +
                                                       " but the header has " +
                                                       std::to_string(header->size()));
        }
        input.push_back((*header)[p - 1]);
      }
      const std::vector<std::string>& out =
          spec_.layouts.empty() ? input : spec_.layouts.front().out;
      group_layouts_.push_back(Layout::written(g.out.empty() ? detail::group_output_names(input, out) : g.out));
    }
    // Groups whose names came out alike (no common prefix or suffix) are numbered.
    for (std::size_t a = 0; a < group_layouts_.size(); ++a) {
      for (std::size_t b = a + 1; b < group_layouts_.size(); ++b) {
        if (group_layouts_[a].out != group_layouts_[b].out) continue;
        for (std::size_t g = 0; g < group_layouts_.size(); ++g) {
          for (std::string& n : group_layouts_[g].out) n += std::to_string(g + 1);
        }
        a = group_layouts_.size();
        break;
      }
    }
    for (const Layout& l : group_layouts_) layouts.push_back(&l);
    if (header != nullptr) {  // no output name may be a field passed through
      std::vector<std::string> out;
      std::vector<std::size_t> used;
      for (std::size_t g = 0; g < groups.size(); ++g) {
        out.insert(out.end(), group_layouts_[g].out.begin(), group_layouts_[g].out.end());
        for (std::size_t p : groups[g].positions) used.push_back(p - 1);
      }
      detail::check_output_names(out, *header, used);
    }
    picker_.emplace(std::move(groups), std::move(layouts));
  }

  static std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ",") + n;
    return s;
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

  // The next line, from the lines given back after a malformed record first (see
  // complete()), then from the input.
  bool next_line(std::string_view& text, std::size_t& line) {
    if (replay_.empty()) {
      if (!in_->next(text)) return false;
      line = in_->line_number();
      return true;
    }
    replayed_ = std::move(replay_.front().text);
    line = replay_.front().line;
    replay_.pop_front();
    text = replayed_;
    return true;
  }

  // The next line that is not blank and not a comment (first non-blank byte '#'). The
  // last comment before the first row is kept: it may be a header.
  // (Inline for the common line: no lines given back, a first byte that starts a field.)
  [[gnu::always_inline]] bool read_line(std::string_view& text) {
    if (!replay_.empty()) return read_line_slow(text, false);
    if (!in_->next(text)) return false;
    line_ = in_->line_number();
    if (!text.empty() && text[0] != ' ' && text[0] != '\t' && text[0] != '#') return true;
    return read_line_slow(text, true);
  }
  // read_line(), `text` a line read already when `have`.
  [[gnu::noinline]] bool read_line_slow(std::string_view& text, bool have) {
    for (;; have = false) {
      if (!have && !next_line(text, line_)) return false;
      if (!text.empty() && text[0] != ' ' && text[0] != '\t' && text[0] != '#') return true;
      const std::string_view t = trim(text);
      if (t.empty()) continue;
      if (t.front() != '#') return true;
      if (!started_) {
        comment_.assign(trim(t.substr(1)));
        comment_line_ = line_;
      }
    }
  }

  // Makes `text` a whole record, checking its quotes: a quoted field may continue on the
  // following lines, but only when it is closed and the record is well formed. Otherwise
  // the record is malformed at its line, and the lines after it are given back to be read
  // again as records of their own (so that one stray quote costs one record, never the
  // rest of the file). Those lines are held at most kMaxLine bytes.
  void complete(std::string_view& text) {
    has_quotes_ = std::memchr(text.data(), '"', text.size()) != nullptr;
    if (!has_quotes_) return;
    check_.reset();
    QuoteCheck::Result r = check_.feed(text);
    if (r == QuoteCheck::Result::malformed) {
      throw InputError({in_->name(), line_, check_.at() + 1}, std::string(check_.what()));
    }
    if (r == QuoteCheck::Result::complete) return;
    const std::size_t opened = check_.opened() + 1;
    joined_.assign(text);
    spanned_.clear();
    const char* why = "a quoted field is not closed before the end of the input";
    std::string_view more;
    std::size_t more_line = 0;
    while (r == QuoteCheck::Result::open) {
      if (!next_line(more, more_line)) break;
      spanned_.push_back({std::string(more), more_line});
      if (joined_.size() + 1 + more.size() > kMaxLine) {
        why = "a quoted field runs past 1 MiB without being closed";
        r = QuoteCheck::Result::malformed;
        break;
      }
      joined_ += '\n';
      joined_.append(more);
      r = check_.feed(std::string_view(joined_).substr(joined_.size() - more.size() - 1));
      if (r == QuoteCheck::Result::malformed) why = "a quoted field that spans lines is followed by text after its closing quote";
    }
    if (r == QuoteCheck::Result::complete) {
      text = joined_;
      return;
    }
    for (auto it = spanned_.rbegin(); it != spanned_.rend(); ++it) replay_.push_front(std::move(*it));
    spanned_.clear();
    throw InputError({in_->name(), line_, opened},
                     std::string("malformed record: ") + why + " (the quote opened here)");
  }

  std::string value_text(const RawField& f) const {
    const std::string_view t = trim(f.raw);
    return t.starts_with('"') ? std::string(trim(detail::csv_unquote(t))) : std::string(t);
  }

  // A first row is a header when it names the rotation's fields, or when none of its
  // fields is a number. A row of numbers with a typo in one of them is a data row, so
  // that only it is reported (and skipped under --keep-going), not every row after it.
  bool is_header(const std::vector<RawField>& fields) const {
    bool any_number = false, all_numbers = true;
    for (const RawField& f : fields) {
      const bool n = parse_value(value_text(f), spec_.unit).has_value();
      any_number = any_number || n;
      all_numbers = all_numbers && n;
    }
    if (all_numbers) return false;
    if (!any_number) return true;
    auto has = [&](const std::string& name) {
      for (const RawField& f : fields) {
        if (value_text(f) == name) return true;
      }
      return false;
    };
    for (const ColumnGroup& g : spec_.groups) {
      if (!g.names.empty() && std::all_of(g.names.begin(), g.names.end(), has)) return true;
    }
    std::vector<std::string> names;
    for (const RawField& f : fields) names.push_back(value_text(f));
    try {
      return detail::match_layout(spec_, names).has_value();
    } catch (const detail::InvalidNames&) {
      return true;  // names, and read_header() says what is wrong with them
    }
  }

  void read_header(const std::vector<RawField>& fields, std::size_t line) {
    header_.clear();
    for (const RawField& f : fields) header_.push_back(value_text(f));
    if (const std::string* twice = detail::repeated_name(header_)) {
      fatal_ = true;  // which of the two is meant cannot be known
      throw InputError({in_->name(), line, 1}, "the header names the field " + *twice + " twice: found " + joined(header_));
    }
    if (grouped_) {
      start_groups(&header_);
      return;
    }
    std::optional<detail::LayoutMatch> match;
    try {
      match = detail::match_layout(spec_, header_);
    } catch (const detail::InvalidNames& e) {
      fatal_ = true;
      throw InputError({in_->name(), line, 1}, std::string(e.what()) + "; found " + joined(header_));
    }
    if (!match) {
      fatal_ = true;
      std::string hint = detail::names_hint(spec_, header_);
      // One field holding another delimiter: the file is delimited otherwise.
      if (hint.empty() && header_.size() == 1) {
        for (const char other : {',', ';', '\t'}) {
          if (other != d_ && header_.front().find(other) != std::string::npos) {
            hint = std::string("the header is one field with the delimiter ") + (d_ == '\t' ? "tab" : std::string(1, d_)) +
                   ", and holds " + (other == '\t' ? "tabs" : std::string("'") + other + "'") +
                   ": is that the delimiter (--delimiter " + (other == '\t' ? "tab" : std::string(1, other)) + ")?";
          }
        }
      }
      if (!hint.empty()) throw InputError({in_->name(), line, 1}, hint + "; found " + joined(header_));
      throw InputError({in_->name(), line, 1}, "the header names no rotation fields: expected " +
                                                  detail::expected_names(spec_) +
                                                  " (or --columns with the names or positions "
                                                  "that hold them); found " + joined(header_) +
                                                  detail::columns_example(spec_, header_));
    }
    detail::check_output_names(match->out, header_, match->fields);
    layout_ = match->layout;
    if (!match->exact) {  // a family's names (the output keeps their prefix and suffix), a time unit
      matched_ = detail::resolved(*match);
      layout_ = &matched_;
    }
    slot_of_field_.assign(header_.size(), -1);
    field_of_slot_.clear();
    for (std::size_t f : match->fields) {
      slot_of_field_[f] = static_cast<int>(field_of_slot_.size());
      field_of_slot_.push_back(f);
    }
    in_order_ = field_of_slot_.size() == header_.size();
    for (std::size_t s = 0; s < field_of_slot_.size() && in_order_; ++s) in_order_ = field_of_slot_[s] == s;
  }

  double number(const RawField& f) const {
    const std::string_view t = trim(f.raw);
    std::optional<double> v = t.starts_with('"') ? parse_number(value_text(f)) : parse_number(t);
    if (!v) v = parse_value(value_text(f), spec_.unit);  // (pi/4, 45 deg, sqrt(2)/2: off the fast path)
    if (!v) throw InputError({in_->name(), line_, f.column}, not_a_number(value_text(f)));
    if (const std::string why = out_of_range(value_text(f), *v); !why.empty()) throw InputError({in_->name(), line_, f.column}, why);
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
      throw InputError({in_->name(), line_, 1},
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

  struct HeldLine {
    std::string text;
    std::size_t line;
  };

  LineInput* in_;
  const InputSpec& spec_;
  char d_;  // the delimiter
  bool grouped_;  // --columns
  std::optional<detail::PositionPicker> picker_;  // ... by position, once known
  std::deque<Layout> group_layouts_;              // ... and each group's output names
  bool started_ = false;
  bool fatal_ = false;
  bool has_quotes_ = false;  // of the record last read
  std::size_t line_ = 0;
  QuoteCheck check_;
  std::string joined_;                  // a record whose quoted field spans lines
  std::vector<HeldLine> spanned_;       // ... and its lines after the first
  std::deque<HeldLine> replay_;         // lines given back after a malformed record
  std::string replayed_;                // the text of the replayed line last read
  std::string comment_;                 // the last comment before the first row
  std::size_t comment_line_ = 0;
  std::vector<RawField> fields_;
  std::vector<double> numbers_;     // fast path, named records: every field's number
  std::vector<std::size_t> starts_, ends_;  // ... and where each field starts and ends
  std::vector<std::string> header_;
  const Layout* layout_ = nullptr;
  Layout matched_;                          // layout_, when a family's names matched
  std::vector<int> slot_of_field_;          // -1: pass-through
  std::vector<std::size_t> field_of_slot_;  // the field of each value, in the layout's order
  bool in_order_ = false;                   // every field a value, in the layout's order
};

// Every row has the fields of the first, in the same order (RFC 4180): under a header,
// its names; without one, its count. A record of another shape (JSON objects with other
// members, a positional record after named ones) is rejected, not written under the wrong
// names.
class CsvWriter : public Writer {
 public:
  CsvWriter(Output& out, int precision, char delimiter, bool header)
      : out_(&out), precision_(precision), d_(delimiter), write_header_(header) {}
  std::unique_ptr<Writer> fork(Output& out) const override {
    auto w = std::make_unique<CsvWriter>(*this);
    w->out_ = &out;
    return w;
  }


  void write(const Record& in, std::span<const double> values) override {
    // The common records: positional, or named with the header's names (compared).
    if (in.passthrough.empty() && in.groups.empty() && values.size() <= 16 &&
        (in.layout == nullptr ? (check_positional(values.size()), true) : header_names(*in.layout, values.size()))) {
      char* p = write_numbers(out_->room(16 * (kMaxNumber + 1)), values, d_, precision_);  // in place
      *p++ = '\n';
      out_->commit(p);
      out_->end_record();
      return;
    }
    write_general(in, values);
  }

 private:
  // write() of a record with names, pass-through fields or groups. (Out of line: the
  // common record's call stays lean.)
  [[gnu::noinline]] void write_general(const Record& in, std::span<const double> values) {
    std::string& b = out_->buffer();
    if (!is_named(in)) {
      check_positional(in.passthrough.size() + values.size());
    } else if (shape_ == Shape::none) {  // a header exactly when the input named its fields
      shape_ = Shape::named;
      names(in, values.size(), [&](const std::string& name) { header_.push_back(name); });
      for (std::size_t n = 0; n < header_.size() && write_header_; ++n) {
        detail::append_csv_field(b, header_[n], d_);
        b += n + 1 < header_.size() ? d_ : '\n';
      }
    } else {
      check_named(in, values.size());
    }
    bool first = true;
    auto sep = [&] {
      if (!first) b += d_;
      first = false;
    };
    for_each_part(
        in, values.size(),
        [&](const Field& f) {
          sep();
          // A raw CSV field as the reader checked it, unless it holds this writer's
          // delimiter unquoted (read with another one): then quoted anew.
          if (f.kind == Field::Kind::csv &&
              (f.text.starts_with('"') || f.text.find(d_) == std::string::npos)) {
            b.append(f.text);
          } else {
            detail::append_csv_field(b, detail::field_text(f), d_);
          }
        },
        [&](const Layout*, std::size_t from, std::size_t count, const Group* g) {
          for (std::size_t n = from; n < from + count; ++n) {
            sep();
            char buf[kMaxNumber];
            b.append(buf, static_cast<std::size_t>(write_number(buf, values[n], precision_) - buf));
          }
          if (g != nullptr && !g->rest.empty()) {  // the rest of the object that held it
            sep();
            detail::append_csv_field(b, g->rest, d_);
          }
        });
    b += '\n';
    out_->end_record();
  }

  enum class Shape { none, named, positional };

  static bool is_named(const Record& in) {
    return in.layout != nullptr || (!in.groups.empty() && in.groups.front().layout != nullptr);
  }

  // Calls name(n) for each field name of a named output record, in order.
  template <class Name>
  static void names(const Record& in, std::size_t out, Name name) {
    for_each_part(
        in, out, [&](const Field& f) { name(f.name); },
        [&](const Layout* l, std::size_t, std::size_t count, const Group* g) {
          for (std::size_t n = 0; n < count && l != nullptr && n < l->out.size(); ++n) name(l->out[n]);
          if (g != nullptr && !g->rest.empty()) name(g->object_key);
        });
  }

  void check_positional(std::size_t count) {
    if (shape_ == Shape::positional && count == count_) return;  // every row after the first
    check_first_positional(count);
  }
  [[gnu::noinline]] void check_first_positional(std::size_t count) {
    if (shape_ == Shape::none) {
      shape_ = Shape::positional;
      count_ = count;
    } else if (shape_ == Shape::named) {
      throw RecordRejected("a record without field names cannot follow the CSV header " +
                           header_text() + " (convert the records separately, or to jsonl)");
    } else if (count != count_) {
      throw RecordRejected("a record of " + std::to_string(count) + " fields cannot follow CSV rows of " +
                           std::to_string(count_));
    }
  }

  // Whether a record of `count` values named by `l` alone (no pass-through fields, no
  // groups) has the header's names: names() of such a record, compared in place.
  // (Out of line: inline, its loop cost the positional record's call 60 instructions.)
  [[gnu::noinline]] bool header_names(const Layout& l, std::size_t count) const {
    const std::size_t n = std::min(count, l.out.size());
    return shape_ == Shape::named && header_.size() == n && std::equal(header_.begin(), header_.end(), l.out.begin());
  }

  void check_named(const Record& in, std::size_t count) {
    if (shape_ == Shape::positional) {
      throw RecordRejected("a record with field names cannot follow CSV rows without a header "
                           "(convert the records separately, or to jsonl)");
    }
    std::size_t at = 0;
    bool same = true;
    names(in, count, [&](const std::string& n) { same = same && at < header_.size() && header_[at++] == n; });
    if (same && at == header_.size()) return;
    std::string have;
    names(in, count, [&](const std::string& n) { have += (have.empty() ? "" : ",") + n; });
    throw RecordRejected("the record's fields " + have + " differ from the CSV header " +
                         header_text() + " (every CSV row has the header's fields, in order)");
  }

  std::string header_text() const {
    std::string s;
    for (const std::string& h : header_) s += (s.empty() ? "" : ",") + h;
    return s;
  }

  Output* out_;
  int precision_;
  char d_;  // the delimiter
  bool write_header_;  // false: --headerless-output (the rows are checked against it all the same)
  Shape shape_ = Shape::none;
  std::vector<std::string> header_;  // the names written, under Shape::named
  std::size_t count_ = 0;            // the fields of every row, under Shape::positional
};

}  // namespace

std::unique_ptr<Reader> make_csv_reader(LineInput& in, const InputSpec& spec) {
  return std::make_unique<CsvReader>(in, spec);
}

std::unique_ptr<Writer> make_csv_writer(Output& out, int precision, char delimiter, bool header) {
  return std::make_unique<CsvWriter>(out, precision, delimiter, header);
}

}  // namespace orient::io
