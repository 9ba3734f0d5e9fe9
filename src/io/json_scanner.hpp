// JSON scanned by hand: one value held whole in memory (a line of JSON Lines, or one
// element of a document), validated as it is read. nlohmann-json's DOM per line measured
// about ten times, and its SAX interface about four times, slower than the CSV path
// (bench/README.md); nlohmann-json unescapes keys and strings that hold escapes.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/chars.hpp"
#include "io/errors.hpp"
#include "io/fields.hpp"
#include "io/number.hpp"
#include "io/text.hpp"

namespace orient::io::json {

inline constexpr int kMaxDepth = 256;  // deeper nesting is refused rather than risking the stack

struct Member {
  std::string key;
  std::string_view raw;  // the value as written
  std::size_t column = 0;
  std::size_t first = 0, count = 0;  // numbers[first, first + count) when numeric
  bool numeric = false;              // a number or an array of numbers
  bool scalar = false;               // a single number
};

// One JSON value, held whole in memory (a line, or one element of a document).
class Scanner {
 public:
  Scanner(std::string_view s, const std::string& source, std::size_t line, std::size_t column0)
      : s_(s), source_(source), line_(line), column0_(column0) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError({source_, line_, column0_ + i_}, what);
  }
  [[noreturn]] void unexpected(const char* expected) const {
    if (i_ >= s_.size()) fail(std::string("unexpected end of the record: expected ") + expected);
    fail(std::string("expected ") + expected + ", found " + shown(s_.substr(i_, 12)));
  }
  void ws() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
  }
  int peek() const { return i_ < s_.size() ? static_cast<unsigned char>(s_[i_]) : -1; }
  bool eat(char c) {
    if (peek() != c) return false;
    ++i_;
    return true;
  }
  std::size_t column() const { return column0_ + i_; }
  std::size_t at() const { return i_; }
  std::string_view since(std::size_t from) const { return s_.substr(from, i_ - from); }
  void end() {
    ws();
    if (i_ != s_.size()) unexpected("the end of the record");
  }

  // A string, checked as nlohmann-json and every other JSON reader will read it: valid
  // escapes, \u surrogates in pairs, and valid UTF-8 (RFC 8259), so that whatever is
  // copied to the output is valid too.
  std::string_view string() {
    const std::size_t from = i_;
    if (!eat('"')) unexpected("a string");
    for (;;) {
      if (i_ >= s_.size()) fail("unterminated string");
      const unsigned char c = static_cast<unsigned char>(s_[i_]);
      if (c == '"') {
        ++i_;
        return since(from);
      }
      if (c < 0x20) fail("control character in a string");
      if (c >= 0x80) {
        const std::size_t n = detail::utf8_sequence(s_, i_);
        if (n == 0) fail("invalid UTF-8 in a string: " + shown(s_.substr(i_, 4)));
        i_ += n;
        continue;
      }
      ++i_;
      if (c != '\\') continue;
      if (i_ >= s_.size()) fail("unterminated string");
      const char e = s_[i_++];
      if (e == 'u') {
        const std::size_t at = i_ - 2;
        const unsigned unit = hex4();
        if (unit >= 0xDC00 && unit <= 0xDFFF) {
          i_ = at;
          fail("a lone low surrogate escape in a string: " + shown(s_.substr(at, 6)));
        }
        if (unit >= 0xD800 && unit <= 0xDBFF) {
          const bool paired = s_.substr(i_).starts_with("\\u") && (i_ += 2, true);
          const unsigned low = paired ? hex4() : 0;
          if (low < 0xDC00 || low > 0xDFFF) {
            i_ = at;
            fail("a high surrogate escape not followed by a low one in a string: " +
                 shown(s_.substr(at, 12)));
          }
        }
      } else if (std::string_view("\"\\/bfnrt").find(e) == std::string_view::npos) {
        fail("bad escape in a string");
      }
    }
  }

  // The four hex digits of a \u escape.
  unsigned hex4() {
    unsigned v = 0;
    for (int n = 0; n < 4; ++n, ++i_) {
      const int c = peek();
      if (c < 0 || !std::isxdigit(c)) fail("bad \\u escape in a string");
      v = v * 16 + static_cast<unsigned>(c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10);
    }
    return v;
  }

  double number() {
    const std::size_t from = i_;
    // The number's characters as far as they go (1.2.3 is one bad number, not 1.2 and a
    // stray .3), of which the whole must be JSON's grammar.
    const std::size_t end = detail::json_number_end(s_, from);
    auto part = [](char c) { return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E'; };
    i_ = end;
    while (i_ < s_.size() && part(s_[i_])) ++i_;
    const std::string_view t = since(from);
    std::optional<double> v;
    if (end == i_ && end > from) {
      double d = 0;
      const char* const begin = s_.data() + from;
      if (chars::parse(begin, begin + t.size(), d).ec == std::errc()) {
        v = d;
      } else {
        v = parse_number(t);  // out of range: as every reader rounds it (io/number.cpp)
      }
    }
    if (!v) {
      i_ = from;
      unexpected("a number");
    }
    if (!std::isfinite(*v)) {  // 1e400: JSON's grammar, but no reader's double
      i_ = from;
      fail("a number beyond the range of a double: " + shown(t));
    }
    return *v;
  }

  // An array of numbers, nested arrays flattened; false (position unchanged) if any
  // element is not a number or an array of numbers. Nested arrays are rows: of one length,
  // never mixed with numbers ([[0,-1],[0,1,0,0],[0,0,1]] is refused, whatever its total).
  bool numbers(std::vector<double>& out, std::vector<std::size_t>& columns, int depth = 0) {
    const std::size_t from = i_, size = out.size();
    if (depth > kMaxDepth) fail("nested too deeply");
    if (!eat('[')) return false;
    ws();
    if (eat(']')) return true;
    std::size_t row = 0;  // the length of the rows so far (0: none yet)
    bool scalars = false;
    for (;;) {
      ws();
      const int c = peek();
      if (c == '[') {
        const std::size_t before = out.size(), at = i_;
        if (!numbers(out, columns, depth + 1)) break;
        const std::size_t length = out.size() - before;
        if (scalars || (row != 0 && length != row)) {  // (not numbers: a pass-through member may hold it)
          stopped(at, scalars ? "a number, as the elements before it (not a row)" : "a row of the length of the rows before it");
          break;
        }
        row = length;
      } else if (c == '-' || (c >= '0' && c <= '9')) {
        if (row != 0) {
          stopped(i_, "a row, as the elements before it (not a number)");
          break;
        }
        scalars = true;
        columns.push_back(column());
        out.push_back(number());
      } else {
        stopped(i_, "a number");
        break;
      }
      ws();
      if (eat(']')) return true;
      if (!eat(',')) {
        stopped(i_, "',' or ']'");
        break;
      }
    }
    i_ = from;
    out.resize(size);
    columns.resize(size);
    return false;
  }

  // Where numbers() last found something else, as an error there.
  [[noreturn]] void fail_at_stop() {
    i_ = stop_;
    unexpected(stop_expected_);
  }

  void skip_value(int depth = 0) {
    if (depth > kMaxDepth) fail("nested too deeply");
    ws();
    const int c = peek();
    if (c == '"') {
      string();
    } else if (c == '{' || c == '[') {
      const char close = c == '{' ? '}' : ']';
      ++i_;
      ws();
      if (eat(close)) return;
      for (;;) {
        if (c == '{') {
          ws();
          string();
          ws();
          if (!eat(':')) unexpected("':'");
        }
        skip_value(depth + 1);
        ws();
        if (eat(close)) return;
        if (!eat(',')) unexpected(c == '{' ? "',' or '}'" : "',' or ']'");
      }
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      number();
    } else {
      for (const char* lit : {"true", "false", "null"}) {
        if (s_.substr(i_).starts_with(lit)) {
          i_ += std::char_traits<char>::length(lit);
          return;
        }
      }
      unexpected("a JSON value");
    }
  }

 private:
  std::string_view s_;
  const std::string& source_;
  std::size_t line_, column0_;
  std::size_t i_ = 0;
  std::size_t stop_ = 0;  // where numbers() found what it did not expect
  const char* stop_expected_ = "a number";
  void stopped(std::size_t at, const char* expected) {
    stop_ = at;
    stop_expected_ = expected;
  }
};

/// The text of a key (a JSON string literal), unescaped.
std::string key_text(std::string_view raw);

}  // namespace orient::io::json
