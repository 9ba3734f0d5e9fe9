// JSON Lines (one record a line) and JSON (one top-level array of records, read and
// written as a stream). A record is an array of numbers (positional) or an object.
//
// Records are scanned by hand: nlohmann-json's DOM per line measured about ten times, and
// its SAX interface about four times, slower than the CSV path (bench/README.md). The
// scanner validates what it reads; nlohmann-json unescapes keys and strings that hold
// escapes and escapes the strings written.
#include <cmath>
#include <deque>
#include <functional>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "io/fields.hpp"
#include "io/number.hpp"
#include "io/text.hpp"

namespace orient::io {

namespace {

constexpr int kMaxDepth = 256;  // deeper nesting is refused rather than risking the stack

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
    while (i_ < s_.size() && std::string_view("+-.0123456789eE").find(s_[i_]) != std::string_view::npos) ++i_;
    const std::string_view t = since(from);
    const std::optional<double> v = detail::is_json_number(t) ? parse_number(t) : std::nullopt;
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
  // element is not a number or an array of numbers.
  bool numbers(std::vector<double>& out, std::vector<std::size_t>& columns, int depth = 0) {
    const std::size_t from = i_, size = out.size();
    if (depth > kMaxDepth) fail("nested too deeply");
    if (!eat('[')) return false;
    ws();
    if (eat(']')) return true;
    for (;;) {
      ws();
      const int c = peek();
      if (c == '[') {
        if (!numbers(out, columns, depth + 1)) break;
      } else if (c == '-' || (c >= '0' && c <= '9')) {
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

std::string key_text(std::string_view raw) {
  if (raw.find('\\') == std::string_view::npos) return std::string(raw.substr(1, raw.size() - 2));
  return nlohmann::json::parse(raw).get<std::string>();
}

// Parses one record (an array of numbers or an object) into `rec`.
class RecordParser {
 public:
  explicit RecordParser(const InputSpec& spec) : spec_(spec) {}

  void parse(std::string_view text, const std::string& source, std::size_t line,
             std::size_t column0, Record& rec) {
    rec.clear();
    rec.line = line;
    Scanner sc(text, source, line, column0);
    sc.ws();
    if (sc.peek() == '[') {
      if (!sc.numbers(rec.values, rec.columns)) sc.fail_at_stop();
      sc.end();
      if (!spec_.groups.empty()) pick_positions(text, source, line, column0, rec);
      return;
    }
    if (!sc.eat('{')) sc.unexpected("a record: an array of numbers or an object");
    members_.clear();
    numbers_.clear();
    number_columns_.clear();
    sc.ws();
    if (!sc.eat('}')) {
      for (;;) {
        sc.ws();
        Member m;
        m.key = key_text(sc.string());
        sc.ws();
        if (!sc.eat(':')) sc.unexpected("':'");
        sc.ws();
        m.column = sc.column();
        const std::size_t from = sc.at();
        m.first = numbers_.size();
        const int c = sc.peek();
        if (c == '-' || (c >= '0' && c <= '9')) {
          number_columns_.push_back(sc.column());
          numbers_.push_back(sc.number());
          m.numeric = m.scalar = true;
        } else if (c == '[' && sc.numbers(numbers_, number_columns_)) {
          m.numeric = true;
        } else {
          sc.skip_value();
        }
        m.count = numbers_.size() - m.first;
        m.raw = sc.since(from);
        add(std::move(m));
        sc.ws();
        if (sc.eat('}')) break;
        if (!sc.eat(',')) sc.unexpected("',' or '}'");
      }
    }
    sc.end();
    if (!spec_.groups.empty()) {
      pick_members(source, line, column0, rec);
      return;
    }
    pick(rec, source, line, column0);
  }

 private:
  // A leaf of an object member: a path, where its "key": value stands in the member's text,
  // and its numbers.
  struct Leaf {
    std::string path;
    std::size_t begin = 0, end = 0;    // of "key": value in the member's raw text
    std::size_t first = 0, count = 0;  // numbers_[first, first + count)
    bool scalar = false, array = false;
  };
  // A rotation inside object member `top`: its leaves (in the group's order), the member's
  // text with them cut out and `hole` where they were, the path of their object.
  struct Nested {
    std::size_t top = 0;
    std::vector<Leaf> leaves;
    std::string text, path, rest;
    std::size_t hole = 0;
    bool array = false;
  };

  // --columns by position in an array of numbers (nested arrays read flat): the other
  // numbers pass through as written.
  void pick_positions(std::string_view text, const std::string& source, std::size_t line,
                      std::size_t column0, Record& rec) {
    numbers_.swap(rec.values);
    number_columns_.swap(rec.columns);
    rec.values.clear();
    rec.columns.clear();
    if (detail::any_names(spec_.groups)) {
      throw InputError({source, line, column0},
                       "--columns names fields, but the record is an array: give positions (--columns 2-5)");
    }
    if (!positions_) positions_.emplace(spec_.groups, std::vector<const Layout*>{});
    positions_->pick(
        numbers_.size(), rec,
        [&](std::size_t i) {
          rec.values.push_back(numbers_[i]);
          rec.columns.push_back(number_columns_[i]);
        },
        [&](std::size_t i) {
          const std::size_t from = number_columns_[i] - column0;
          std::size_t to = from;
          while (to < text.size() && std::string_view("+-.0123456789eE").find(text[to]) != std::string_view::npos) ++to;
          return Field{"", std::string(text.substr(from, to - from)), Field::Kind::json};
        },
        [&](std::size_t p) {
          throw InputError({source, line, column0}, "--columns names value " + std::to_string(p) +
                                                        " but the array has " +
                                                        std::to_string(numbers_.size()));
        });
  }

  // --columns by member name: each group's members are its values (one member holding an
  // array of numbers is a group by itself, written back nested in its place); the other
  // members pass through.
  void pick_members(const std::string& source, std::size_t line, std::size_t column0, Record& rec) {
    std::vector<ColumnGroup> groups;
    std::vector<const Layout*> layouts;
    std::vector<Nested> nested_of_group(spec_.groups.size());
    for (std::size_t g = 0; g < spec_.groups.size(); ++g) {
      const ColumnGroup& cg = spec_.groups[g];
      if (cg.names.empty()) {
        throw InputError({source, line, column0},
                         "--columns gives positions, but the record is an object: give member names");
      }
      ColumnGroup resolved;
      bool array_member = false;
      const Member* first = member(cg.names.front());
      if (first == nullptr && cg.names.front().find('.') != std::string::npos) {
        // A member path (orientation.x, pose.q): the rotation inside an object member.
        nested_of_group[g] = nested_group(cg.names, source, line, column0);
        const Nested& n = nested_of_group[g];
        resolved.positions.push_back(n.top + 1);
        layouts.push_back(n.array ? &group_layouts(g).leaf_nested : &group_layouts(g).leaf_flat);
        groups.push_back(std::move(resolved));
        continue;
      } else {
        // Numbers, and at most one member holding an array ({"t": 0, "q": [...]} with
        // --columns t,q): the array's numbers in its place among them.
        std::size_t array_at = cg.names.size();
        for (std::size_t k = 0; k < cg.names.size(); ++k) {
          const std::string& name = cg.names[k];
          const Member* m = member(name);
          const bool array = m != nullptr && m->numeric && !m->scalar;
          if (m == nullptr || !(m->scalar || array)) not_a_value(name, m, source, line, column0);
          if (array && array_at != cg.names.size()) {
            throw InputError({source, line, m->column}, "--columns group " + cg.names[array_at] + "," + name +
                                                            ": two members hold arrays; one group takes one");
          }
          if (array) array_at = k;
          resolved.positions.push_back(static_cast<std::size_t>(m - members_.data()) + 1);
        }
        array_member = array_at != cg.names.size();
        if (array_member && cg.names.size() > 1) {
          layouts.push_back(&mixed_layout(g, array_at));
          groups.push_back(std::move(resolved));
          continue;
        }
      }
      layouts.push_back(array_member ? &group_layouts(g).nested : &group_layouts(g).flat);
      groups.push_back(std::move(resolved));
    }
    for (std::size_t g = 0; g < groups.size(); ++g) {  // one member holds one group at most
      for (std::size_t h = 0; h < g; ++h) {
        if (groups[g].positions.front() == groups[h].positions.front() &&
            (!nested_of_group[g].leaves.empty() || !nested_of_group[h].leaves.empty())) {
          throw InputError({source, line, column0}, "two --columns groups are in the member " +
                                                        members_[groups[g].positions.front() - 1].key +
                                                        ": give them as one");
        }
      }
    }
    place(std::move(groups), std::move(layouts), nested_of_group, rec);
  }

  // Puts the resolved groups in the record: their values, the other members passed
  // through, and for a rotation inside an object member, that member's text around it.
  void place(std::vector<ColumnGroup> groups, std::vector<const Layout*> layouts,
             std::vector<Nested>& nested_of_group, Record& rec) {
    detail::PositionPicker picker(std::move(groups), std::move(layouts));
    const std::vector<std::size_t> order = picker.order();
    picker.pick(
        members_.size(), rec,
        [&](std::size_t i) {
          for (const Nested& n : nested_of_group) {
            if (n.leaves.empty() || n.top != i) continue;
            for (const Leaf& leaf : n.leaves) {
              for (std::size_t k = leaf.first; k < leaf.first + leaf.count; ++k) {
                rec.values.push_back(numbers_[k]);
                rec.columns.push_back(number_columns_[k]);
              }
            }
            return;
          }
          const Member& m = members_[i];
          for (std::size_t n = m.first; n < m.first + m.count; ++n) {
            rec.values.push_back(numbers_[n]);
            rec.columns.push_back(number_columns_[n]);
          }
        },
        [&](std::size_t i) { return Field{members_[i].key, std::string(members_[i].raw), Field::Kind::json}; },
        [](std::size_t) {});
    for (std::size_t k = 0; k < rec.groups.size(); ++k) {
      Nested& n = nested_of_group[order[k]];
      if (n.leaves.empty()) continue;
      Group& g = rec.groups[k];
      g.object_key = members_[n.top].key;
      g.object_text = std::move(n.text);
      g.hole = n.hole;
      g.path = std::move(n.path);
      g.rest = std::move(n.rest);
    }
  }

  // A rotation whose names a tool's family matches inside an object member, without
  // --columns ({"pose": {"orientation": {"x": ...}}}): written back in its place.
  bool pick_nested_family(Record& rec, const std::string& source, std::size_t line, std::size_t column0) {
    std::vector<Leaf> leaves;
    std::vector<std::size_t> tops;
    flatten_members(source, line, leaves, tops);
    if (leaves.empty()) return false;
    keys_.clear();
    for (const Leaf& leaf : leaves) keys_.push_back(leaf.path);
    const std::optional<detail::LayoutMatch> match = match_keys({source, line, column0});
    if (!match) return false;
    std::vector<Nested> nested(1);
    nested.front() = nested_group(match->matched, source, line, column0);
    const std::vector<std::string> last = last_parts(match->matched);
    family_ = *match->layout;
    family_.in = last;
    family_.out = detail::group_output_names(last, match->layout->out);
    std::vector<ColumnGroup> group(1);
    group.front().positions.push_back(nested.front().top + 1);
    place(std::move(group), {&family_}, nested, rec);
    return true;
  }

  // keys_ matched against the layouts (detail::match_layout), errors at `where`.
  std::optional<detail::LayoutMatch> match_keys(const Position& where) const {
    try {
      return detail::match_layout(spec_, keys_);
    } catch (const detail::InvalidNames& e) {
      throw InputError(where, e.what());
    }
  }

  // The leaves of every object member, and the member each is in.
  void flatten_members(const std::string& source, std::size_t line, std::vector<Leaf>& leaves,
                       std::vector<std::size_t>& tops) {
    for (std::size_t t = 0; t < members_.size(); ++t) {
      if (members_[t].raw.empty() || members_[t].raw.front() != '{') continue;
      Scanner sc(members_[t].raw, source, line, members_[t].column);
      flatten(sc, members_[t].key + ".", t, leaves, tops, 0);
    }
  }

  // "pose.orientation.x" -> "x", for each name.
  static std::vector<std::string> last_parts(const std::vector<std::string>& names) {
    std::vector<std::string> last;
    for (const std::string& n : names) last.push_back(n.substr(n.rfind('.') + 1));
    return last;
  }

  // The leaves of one object member, flattened to dotted paths (pose.orientation.x).
  void flatten(Scanner& sc, const std::string& prefix, std::size_t top, std::vector<Leaf>& out,
               std::vector<std::size_t>& tops, int depth) {
    if (depth > kMaxDepth) sc.fail("nested too deeply");
    sc.eat('{');
    sc.ws();
    if (sc.eat('}')) return;
    for (;;) {
      sc.ws();
      Leaf leaf;
      leaf.begin = sc.at();
      leaf.path = prefix + key_text(sc.string());
      sc.ws();
      sc.eat(':');
      sc.ws();
      const int c = sc.peek();
      leaf.first = numbers_.size();
      if (c == '{') {
        const std::size_t before = out.size();
        flatten(sc, leaf.path + ".", top, out, tops, depth + 1);
        if (out.size() == before) {  // an empty object is content of its own
          leaf.end = sc.at();
          out.push_back(std::move(leaf));
          tops.push_back(top);
        }
      } else {
        if (c == '-' || (c >= '0' && c <= '9')) {
          number_columns_.push_back(sc.column());
          numbers_.push_back(sc.number());
          leaf.scalar = true;
        } else if (c == '[' && sc.numbers(numbers_, number_columns_)) {
          leaf.array = true;
        } else {
          sc.skip_value();
        }
        leaf.count = numbers_.size() - leaf.first;
        leaf.end = sc.at();
        out.push_back(std::move(leaf));
        tops.push_back(top);
      }
      sc.ws();
      if (sc.eat('}')) return;
      sc.eat(',');
    }
  }

  // The group of member paths `names`, which must all lie in one object member.
  Nested nested_group(const std::vector<std::string>& names, const std::string& source,
                      std::size_t line, std::size_t column0) {
    std::vector<Leaf> leaves;
    std::vector<std::size_t> tops;
    flatten_members(source, line, leaves, tops);
    Nested n;
    std::size_t in_top = 0;
    for (const std::string& name : names) {
      std::size_t k = 0;
      while (k < leaves.size() && leaves[k].path != name) ++k;
      if (k == leaves.size()) throw InputError({source, line, column0}, "field " + name + " is missing");
      const Leaf& leaf = leaves[k];
      const bool array = names.size() == 1 && leaf.array;
      if (!leaf.scalar && !array) {
        throw InputError({source, line, column0}, "field " + name + " is not a number");
      }
      if (!n.leaves.empty() && tops[k] != n.top) {
        throw InputError({source, line, column0},
                         "the fields of one --columns group must be in one object member: " + name);
      }
      n.top = tops[k];
      n.array = array;
      n.leaves.push_back(leaf);
    }
    for (std::size_t k = 0; k < leaves.size(); ++k) in_top += tops[k] == n.top ? 1U : 0U;
    const bool rest = in_top > n.leaves.size();
    // Cut the leaves out of the member's text, the last first so that offsets hold; the
    // first (in the text) leaves the hole, the others go with the comma before them.
    std::vector<const Leaf*> by_place;
    for (const Leaf& leaf : n.leaves) by_place.push_back(&leaf);
    std::sort(by_place.begin(), by_place.end(), [](const Leaf* a, const Leaf* b) { return a->begin < b->begin; });
    n.text = std::string(members_[n.top].raw);
    for (std::size_t k = by_place.size(); k-- > 0;) {
      const Leaf& leaf = *by_place[k];
      std::size_t from = leaf.begin;
      if (k != 0) {
        while (from > 0 && n.text[from - 1] != ',') --from;
        if (from > 0) --from;
      }
      n.text.erase(from, leaf.end - from);
      if (k == 0) n.hole = from;
    }
    const std::string& path = n.leaves.front().path;
    n.path = path.substr(0, path.rfind('.') + 1);
    if (rest) {  // the text without the hole, and without the comma beside it
      n.rest = n.text;
      std::size_t before = n.hole, after = n.hole;
      while (before > 0 && (n.rest[before - 1] == ' ' || n.rest[before - 1] == '\t')) --before;
      while (after < n.rest.size() && (n.rest[after] == ' ' || n.rest[after] == '\t')) ++after;
      if (before > 0 && n.rest[before - 1] == ',') {
        n.rest.erase(before - 1, n.hole - before + 1);
      } else if (after < n.rest.size() && n.rest[after] == ',') {
        n.rest.erase(n.hole, after - n.hole + 1);
      }
    }
    return n;
  }

  struct GroupLayouts {
    Layout flat, nested;
    Layout leaf_flat, leaf_nested;  // of member paths: named by their last parts
    std::map<std::size_t, Layout> mixed;  // numbers around the array at the key's place
  };
  // The output layouts of --columns group g: flat names derived from its member names, or
  // (one member holding an array) the same member, nested.
  GroupLayouts& group_layouts(std::size_t g) {
    while (group_layouts_.size() <= g) {
      const ColumnGroup& cg = spec_.groups[group_layouts_.size()];
      const std::vector<std::string> out = spec_.layouts.empty() ? cg.names : spec_.layouts.front().out;
      GroupLayouts l;
      l.flat = {cg.names, detail::group_output_names(cg.names, out), false, "", 0};
      const std::size_t rows = out.size() == 9 ? 3U : out.size() == 16 ? 4U : 0U;
      l.nested = {cg.names, out, true, cg.names.front(), rows};
      const std::vector<std::string> leaves = last_parts(cg.names);
      l.leaf_flat = {leaves, detail::group_output_names(leaves, out), false, "", 0};
      l.leaf_nested = {leaves, out, true, leaves.front(), rows};
      group_layouts_.push_back(std::move(l));
    }
    return group_layouts_[g];
  }

  // The output layout of group g whose member `at` holds an array among numbers: the
  // numbers before it and after it members of their own again, the array's values (the
  // command's output values between them) nested in it. {"t": 0, "q": [...]}.
  const Layout& mixed_layout(std::size_t g, std::size_t at) {
    GroupLayouts& gl = group_layouts(g);
    const auto found = gl.mixed.find(at);
    if (found != gl.mixed.end()) return found->second;
    const std::vector<std::string>& names = spec_.groups[g].names;
    const std::size_t trailing = names.size() - at - 1;
    // The command's names of the values between (its first layout's, less as many at
    // each end as the group has numbers there), for formats that write them flat.
    std::vector<std::string> middle = spec_.layouts.empty() ? std::vector<std::string>{} : spec_.layouts.front().out;
    if (middle.size() >= at + trailing) {
      middle.erase(middle.end() - static_cast<std::ptrdiff_t>(trailing), middle.end());
      middle.erase(middle.begin(), middle.begin() + static_cast<std::ptrdiff_t>(at));
    }
    Layout l;
    l.in = names;
    l.out.assign(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(at));
    l.out.insert(l.out.end(), middle.begin(), middle.end());
    l.out.insert(l.out.end(), names.end() - static_cast<std::ptrdiff_t>(trailing), names.end());
    l.nested = true;
    l.nested_out = names[at];
    l.group = middle.size() == 9 ? 3U : middle.size() == 16 ? 4U : 0U;
    l.leading = at;
    l.trailing = trailing;
    return gl.mixed.emplace(at, std::move(l)).first->second;
  }

  // Members named as tools name them (qw, orientation_w, roll): detail::match_layout. The
  // output keeps their prefix and suffix.
  bool pick_family(Record& rec, const std::string& source, std::size_t line, std::size_t column0) {
    keys_.clear();
    for (const Member& m : members_) keys_.push_back(m.key);
    const std::optional<detail::LayoutMatch> match = match_keys({source, line, column0});
    if (!match) return false;
    if (match->matched != family_.in) {
      family_ = *match->layout;
      family_.in = match->matched;
      family_.out = detail::group_output_names(match->matched, match->layout->out);
    }
    std::vector<ColumnGroup> group(1);
    for (std::size_t f : match->fields) {
      if (!members_[f].scalar) not_a_value(members_[f].key, &members_[f], source, line, column0);
      group.front().positions.push_back(f + 1);
    }
    // One group, written as the record's only rotation (values_at, layout).
    detail::PositionPicker picker(std::move(group), {&family_});
    picker.pick(
        members_.size(), rec,
        [&](std::size_t i) {
          rec.values.push_back(numbers_[members_[i].first]);
          rec.columns.push_back(number_columns_[members_[i].first]);
        },
        [&](std::size_t i) { return Field{members_[i].key, std::string(members_[i].raw), Field::Kind::json}; },
        [](std::size_t) {});
    rec.layout = &family_;
    rec.values_at = rec.groups.front().at;
    rec.groups.clear();
    return true;
  }

  // "field z is missing", "... is null", "... is a string": why a named field holds no value.
  [[noreturn]] void not_a_value(const std::string& name, const Member* m, const std::string& source,
                                std::size_t line, std::size_t column0) const {
    if (m == nullptr) throw InputError({source, line, column0}, "field " + name + " is missing");
    const std::string_view raw = m->raw;
    const char* what = raw == "null" ? "null"
                       : raw.starts_with('"') ? "a string, not a number"
                       : raw.starts_with('[') ? "an array, not a number"
                       : raw.starts_with('{') ? "an object, not a number"
                                              : "not a number";
    throw InputError({source, line, m->column}, "field " + name + " is " + what + ": " + shown(raw));
  }

  const Member* member(const std::string& key) const {
    for (const Member& m : members_) {
      if (m.key == key) return &m;
    }
    return nullptr;
  }

  // A key given twice keeps its first place and its last value, as jq and Miller read it.
  void add(Member&& m) {
    for (Member& earlier : members_) {
      if (earlier.key.size() == m.key.size() && earlier.key == m.key) {
        m.key = std::move(earlier.key);
        earlier = std::move(m);
        return;
      }
    }
    members_.push_back(std::move(m));
  }

  const Member* find(const std::string& key, bool scalar) const {
    for (const Member& m : members_) {
      if (m.key == key) return (scalar ? m.scalar : m.numeric) ? &m : nullptr;
    }
    return nullptr;
  }

  void pick(Record& rec, const std::string& source, std::size_t line, std::size_t column0) {
    for (const Layout& l : spec_.layouts) {
      bool all = !l.in.empty();
      for (const std::string& name : l.in) all = all && find(name, !l.nested) != nullptr;
      if (!all) continue;
      rec.layout = &l;
      std::size_t first_used = members_.size();
      for (const std::string& name : l.in) {
        const Member* m = find(name, !l.nested);
        if (m == nullptr) continue;  // (found above)
        first_used = std::min(first_used, static_cast<std::size_t>(m - members_.data()));
        for (std::size_t n = m->first; n < m->first + m->count; ++n) {
          rec.values.push_back(numbers_[n]);
          rec.columns.push_back(number_columns_[n]);
        }
      }
      for (std::size_t n = 0; n < members_.size(); ++n) {
        const Member& m = members_[n];
        if (n == first_used) rec.values_at = rec.passthrough.size();
        if (std::find(l.in.begin(), l.in.end(), m.key) != l.in.end()) continue;
        rec.passthrough.push_back({m.key, std::string(m.raw), Field::Kind::json});
      }
      return;
    }
    if (pick_family(rec, source, line, column0)) return;
    if (pick_nested_family(rec, source, line, column0)) return;
    // The flat layout with the most of its names present says which field is wrong.
    const Layout* closest = nullptr;
    std::size_t most = 0;
    for (const Layout& l : spec_.layouts) {
      std::size_t present = 0;
      for (const std::string& name : l.in) present += member(name) != nullptr ? 1U : 0U;
      if (!l.nested && present > most) {
        most = present;
        closest = &l;
      }
    }
    if (closest != nullptr) {
      for (const std::string& name : closest->in) {
        const Member* m = member(name);
        if (m == nullptr || !m->scalar) not_a_value(name, m, source, line, column0);
      }
    }
    throw InputError({source, line, column0},
                     "the object names no rotation fields: expected " +
                         detail::expected_names(spec_) + " (or --columns)");
  }

  const InputSpec& spec_;
  std::optional<detail::PositionPicker> positions_;  // --columns by position
  std::deque<GroupLayouts> group_layouts_;           // --columns by name
  Layout family_;                                    // the layout of pick_family's last match
  std::vector<std::string> keys_;
  std::vector<Member> members_;
  std::vector<double> numbers_;
  std::vector<std::size_t> number_columns_;
};

class JsonlReader : public Reader {
 public:
  JsonlReader(LineInput& in, const InputSpec& spec) : in_(in), parser_(spec) {}

  bool next(Record& rec) override {
    std::string_view line;
    while (in_.next(line)) {
      if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
      parser_.parse(line, in_.name(), in_.line_number(), 1, rec);
      return true;
    }
    return false;
  }

 private:
  LineInput& in_;
  RecordParser parser_;
};

// A document holding one array of records, read element by element in constant memory.
class JsonDocumentReader : public Reader {
 public:
  JsonDocumentReader(LineInput& in, const InputSpec& spec)
      : in_(in), parser_(spec), accepts_(spec.accepts) {}

  bool next(Record& rec) override {
    if (!pending_.empty()) {
      rec = std::move(pending_.front());
      pending_.pop_front();
      return true;
    }
    if (pending_error_) {
      const InputError e = *pending_error_;
      pending_error_.reset();
      throw e;
    }
    if (!element(rec)) return false;
    if (first_ && accepts_ && positional(rec) && !accepts_(rec.values.size())) one_matrix(rec);
    first_ = false;
    return true;
  }

 private:
  static bool positional(const Record& r) { return r.layout == nullptr && r.groups.empty(); }

  // [[0,-1,0],[1,0,0],[0,0,1]], numpy's print of a matrix: a document of rows that the
  // command does not take one by one, but does all together, is one record. (Looked for
  // only when the first element is refused, so a stream of records costs nothing.)
  void one_matrix(Record& rec) {
    constexpr std::size_t kMaxValues = 16;
    pending_.push_back(rec);
    std::size_t total = rec.values.size();
    bool all_positional = true;
    try {
      Record more;
      while (total <= kMaxValues && element(more)) {
        all_positional = all_positional && positional(more);
        total += more.values.size();
        pending_.push_back(std::move(more));
      }
    } catch (const InputError& e) {
      pending_error_ = e;
    }
    if (state_ == State::done && !pending_error_ && all_positional && accepts_(total)) {
      Record whole = std::move(pending_.front());
      for (std::size_t k = 1; k < pending_.size(); ++k) {
        whole.values.insert(whole.values.end(), pending_[k].values.begin(), pending_[k].values.end());
        whole.columns.insert(whole.columns.end(), pending_[k].columns.begin(), pending_[k].columns.end());
      }
      pending_.clear();
      rec = std::move(whole);
      return;
    }
    rec = std::move(pending_.front());
    pending_.pop_front();
  }

  bool element(Record& rec) {
    if (state_ == State::done) return false;
    if (state_ == State::start) {
      skip_ws();
      if (get() != '[') fatal("expected '[' to open the array of records");
      state_ = State::first;
    }
    skip_ws();
    if (state_ == State::first && peek() == ']') {
      get();
      return close();
    }
    if (state_ == State::between) {
      const int c = get();
      if (c == ']') return close();
      if (c != ',') fatal("expected ',' or ']' between records");
      skip_ws();
    }
    state_ = State::between;
    const std::size_t line = line_, column = column_;
    capture();
    parser_.parse(element_, in_.name(), line, column, rec);
    return true;
  }

  enum class State { start, first, between, done };

  int peek() { return in_.peek(); }
  int get() {
    const int c = in_.get();
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else if (c >= 0) {
      ++column_;
    }
    return c;
  }
  void skip_ws() {
    while (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r') get();
  }
  [[noreturn]] void fatal(const std::string& what) {
    state_ = State::done;
    throw InputError({in_.name(), line_, column_}, what);
  }
  bool close() {
    skip_ws();
    if (peek() >= 0) fatal("unexpected text after the array of records");
    state_ = State::done;
    return false;
  }
  // Copies one element (an array or object) into element_, strings respected.
  void capture() {
    element_.clear();
    const int open = peek();
    if (open != '{' && open != '[') fatal("expected a record: an array of numbers or an object");
    int depth = 0;
    bool in_string = false;
    for (;;) {
      const int c = get();
      if (c < 0) fatal("unexpected end of the document inside a record");
      element_ += static_cast<char>(c);
      if (element_.size() > kMaxLine) fatal("record longer than " + std::to_string(kMaxLine) + " bytes");
      if (in_string) {
        if (c == '\\') {
          const int e = get();
          if (e < 0) fatal("unexpected end of the document inside a string");
          element_ += static_cast<char>(e);
        } else if (c == '"') {
          in_string = false;
        }
      } else if (c == '"') {
        in_string = true;
      } else if (c == '{' || c == '[') {
        ++depth;
      } else if ((c == '}' || c == ']') && --depth == 0) {
        return;
      }
    }
  }

  LineInput& in_;
  RecordParser parser_;
  std::function<bool(std::size_t)> accepts_;
  bool first_ = true;
  std::deque<Record> pending_;                 // read ahead by one_matrix()
  std::optional<InputError> pending_error_;    // ... and the error that ended it
  State state_ = State::start;
  std::size_t line_ = 1, column_ = 1;
  std::string element_;
};

class JsonWriter : public Writer {
 public:
  JsonWriter(Output& out, int precision, bool document)
      : out_(out), precision_(precision), document_(document) {}

  void write(const Record& in, std::span<const double> values) override {
    check_text(in);
    std::string& b = out_.buffer();
    if (document_) b += count_++ == 0 ? "[\n" : ",\n";
    const bool named = in.layout != nullptr || (!in.groups.empty() && in.groups.front().layout != nullptr);
    if (!named && in.passthrough.empty()) {
      array(values, 0);
    } else if (!named) {
      positional(in, values);
    } else {
      object(in, values);
    }
    if (!document_) b += '\n';
    out_.end_record();
  }

  void finish() override {
    if (!document_) return;
    out_.buffer() += count_ == 0 ? "[]\n" : "\n]\n";
  }

 private:
  // JSON text is UTF-8 (RFC 8259): a CSV field or header name that is not (Latin-1 from an
  // old spreadsheet) is refused before anything of the record is written. Names and values
  // from JSON input were checked by its reader.
  static void check_text(const Record& in) {
    for (const Field& f : in.passthrough) {
      if (f.kind == Field::Kind::json) continue;
      if (!detail::is_valid_utf8(f.name)) {
        throw RecordRejected("the field name " + shown(f.name) + " is not valid UTF-8, as JSON requires");
      }
      if (!detail::is_valid_utf8(f.text)) {
        throw RecordRejected("field " + shown(f.name) + " is not valid UTF-8, as JSON requires: " +
                             shown(f.text));
      }
    }
  }

  // A number JSON readers read as the number it says: 1e400 is JSON's grammar but no
  // reader's double, so it is written as a string.
  static bool is_finite_json_number(const std::string& text) {
    if (!detail::is_json_number(text)) return false;
    const std::optional<double> v = parse_number(text);
    return v && std::isfinite(*v);
  }

  void array(std::span<const double> values, std::size_t group) {
    std::string& b = out_.buffer();
    b += '[';
    for (std::size_t n = 0; n < values.size(); ++n) {
      if (n != 0) b += ',';
      if (group != 0 && n % group == 0) b += '[';
      append_number(b, values[n], precision_);
      if (group != 0 && n % group == group - 1) b += ']';
    }
    b += ']';
  }

  // A pass-through field's value: JSON as it came, or a CSV field as a number when it is
  // one JSON can read, else as a string.
  void field_value(const Field& f) {
    std::string& b = out_.buffer();
    if (f.kind == Field::Kind::json) {
      b.append(f.text);  // checked by the JSON reader
      return;
    }
    const std::string text = detail::field_text(f);
    if (is_finite_json_number(text)) {
      b.append(text);
    } else {
      detail::append_json_string(b, text);
    }
  }

  // An array whose other elements (--columns by position) stay in place.
  void positional(const Record& in, std::span<const double> values) {
    std::string& b = out_.buffer();
    b += '[';
    bool first = true;
    for_each_part(
        in, values.size(),
        [&](const Field& f) {
          if (!first) b += ',';
          first = false;
          field_value(f);
        },
        [&](const Layout*, std::size_t from, std::size_t count, const Group*) {
          for (std::size_t n = from; n < from + count; ++n) {
            if (!first) b += ',';
            first = false;
            append_number(b, values[n], precision_);
          }
        });
    b += ']';
  }

  void object(const Record& in, std::span<const double> values) {
    std::string& b = out_.buffer();
    b += '{';
    bool first = true;
    auto key = [&](std::string_view k) {
      if (!first) b += ',';
      first = false;
      detail::append_json_string(b, k);
      b += ':';
    };
    for_each_part(
        in, values.size(),
        [&](const Field& f) {
          key(f.name);
          field_value(f);
        },
        [&](const Layout* l, std::size_t from, std::size_t count, const Group* g) {
          if (l == nullptr) return;
          const bool inside = g != nullptr && !g->object_key.empty();
          if (inside) {  // the object that held the rotation, with the output in its place
            key(g->object_key);
            b.append(g->object_text, 0, g->hole);
            first = true;
          }
          if (!l->parts.empty() && !l->flat_out) {  // --to all: a member a representation
            std::size_t at = from;
            for (const Part& p : l->parts) {
              key(p.name);
              array(values.subspan(at, p.count), p.rows);
              at += p.count;
            }
          } else if (l->nested && !l->flat_out) {
            const std::size_t lead = std::min(l->leading, count);
            const std::size_t trail = std::min(l->trailing, count - lead);
            for (std::size_t n = 0; n < lead; ++n) {
              key(l->out[n]);
              append_number(b, values[from + n], precision_);
            }
            key(l->nested_out);
            array(values.subspan(from + lead, count - lead - trail), l->group);
            for (std::size_t n = count - trail; n < count; ++n) {
              key(l->out[l->out.size() - (count - n)]);
              append_number(b, values[from + n], precision_);
            }
          } else {
            for (std::size_t n = 0; n < count && n < l->out.size(); ++n) {
              key(l->out[n]);
              append_number(b, values[from + n], precision_);
            }
          }
          if (inside) {
            b.append(g->object_text, g->hole);
            first = false;
          }
        });
    b += '}';
  }

  Output& out_;
  int precision_;
  bool document_;
  std::size_t count_ = 0;
};

}  // namespace

std::unique_ptr<Reader> make_jsonl_reader(LineInput& in, const InputSpec& spec) {
  return std::make_unique<JsonlReader>(in, spec);
}
std::unique_ptr<Reader> make_json_reader(LineInput& in, const InputSpec& spec) {
  return std::make_unique<JsonDocumentReader>(in, spec);
}
std::unique_ptr<Writer> make_json_writer(Output& out, int precision, bool document) {
  return std::make_unique<JsonWriter>(out, precision, document);
}

}  // namespace orient::io
