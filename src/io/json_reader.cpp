// JSON Lines (one record a line) and JSON (one top-level array of records, read as a
// stream). A record is an array of numbers (positional) or an object, whose members are
// chosen by name as the CSV header's fields are (detail::match_layout): flat members, one
// member holding an array ({"quat": [...]}), or members inside an object member
// ({"pose": {"orientation": {...}}}), written back in place.
#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "io/fields.hpp"
#include "io/json_scanner.hpp"
#include "io/number.hpp"
#include "io/text.hpp"

namespace orient::io {

namespace json {

std::string key_text(std::string_view raw) {
  if (raw.find('\\') == std::string_view::npos) return std::string(raw.substr(1, raw.size() - 2));
  return nlohmann::json::parse(raw).get<std::string>();
}

}  // namespace json

namespace {

using json::kMaxDepth;
using json::key_text;
using json::Member;
using json::Scanner;

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

// Parses one record (an array of numbers or an object) into `rec`.
class RecordParser {
 public:
  explicit RecordParser(const InputSpec& spec) : spec_(spec) {}

  void parse(std::string_view text, const std::string& source, std::size_t line,
             std::size_t column0, Record& rec) {
    read(text, source, line, column0, rec);
    if (!spec_.keep_time) return;
    // The time's text (InputSpec::keep_time): the number at its column, as written.
    const bool named = rec.layout != nullptr || !rec.groups.empty();
    const std::size_t k = !rec.groups.empty() ? rec.groups.front().first : named ? 0 : spec_.positional_time;
    if (k >= rec.columns.size() || rec.columns[k] < column0) return;
    const std::string_view from = text.substr(std::min(text.size(), rec.columns[k] - column0));
    std::size_t end = 0;
    while (end < from.size() && std::string_view("+-.0123456789eE").find(from[end]) != std::string_view::npos) ++end;
    rec.time.assign(from.substr(0, end));
  }

 private:
  void read(std::string_view text, const std::string& source, std::size_t line, std::size_t column0, Record& rec) {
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
        const std::size_t key_column = sc.column();
        m.key = key_text(sc.string());
        for (const Member& earlier : members_) {  // which of the two is meant cannot be known
          if (earlier.key == m.key) throw InputError({source, line, key_column}, "the field " + m.key + " is given twice");
        }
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
        members_.push_back(std::move(m));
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

  // A leaf of an object member: a path, where its "key": value stands in the member's text,
  // and its numbers.
  struct Leaf {
    std::string path;
    std::size_t begin = 0, end = 0;    // of "key": value in the member's raw text
    std::size_t first = 0, count = 0;  // numbers_[first, first + count)
    bool scalar = false, array = false;
  };
  // Values inside object member `top`: its leaves (in the values' order), the member's text
  // with them cut out and the holes where the output goes, the text without them at all.
  struct Nested {
    std::size_t top = 0;
    std::vector<Leaf> leaves;
    std::string text, rest;
    std::vector<Hole> holes;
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
      const Member* first = member(cg.names.front());
      if (first == nullptr && cg.names.front().find('.') != std::string::npos) {
        // A member path (orientation.x, pose.q): the values inside an object member.
        nested_of_group[g] = nested_group(cg.names, {cg.names.size()}, {out_count(cg)}, source, line, column0);
        const Nested& n = nested_of_group[g];
        resolved.positions.push_back(n.top + 1);
        layouts.push_back(n.array ? &group_layouts(g).leaf_nested : &group_layouts(g).leaf_flat);
        groups.push_back(std::move(resolved));
        continue;
      }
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
      const bool array_member = array_at != cg.names.size();
      if (array_member && cg.names.size() > 1) {
        layouts.push_back(&mixed_layout(g, array_at));
      } else {
        layouts.push_back(array_member ? &group_layouts(g).nested : &group_layouts(g).flat);
      }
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
  // through, and for values inside an object member, that member's text around them.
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
      g.holes = std::move(n.holes);
      g.rest = std::move(n.rest);
    }
  }

  // Values whose names a family matches inside an object member, without --columns
  // ({"pose": {"orientation": {"x": ...}}}): written back in their places.
  bool pick_nested_family(Record& rec, const std::string& source, std::size_t line, std::size_t column0) {
    std::vector<Leaf> leaves;
    std::vector<std::size_t> tops;
    flatten_members(source, line, leaves, tops);
    if (leaves.empty()) return false;
    keys_.clear();
    for (const Leaf& leaf : leaves) keys_.push_back(leaf.path);
    const std::optional<detail::LayoutMatch> match = match_keys({source, line, column0});
    if (!match) return false;
    std::vector<std::string> paths;
    for (std::size_t f : match->fields) paths.push_back(keys_[f]);
    // A hole for each family: the output values that keep its names go where its fields
    // were (a pose's position in its object, the rotation in its; the others with the first).
    const Layout& l = *match->layout;
    std::vector<std::size_t> runs, counts(l.families.size(), 0);
    for (const Family& f : l.families) runs.push_back(f.position != 0 ? 1 : f.forms.front().size());
    for (const OutNames& o : l.outs) counts[o.source < 0 ? 0 : static_cast<std::size_t>(o.source)] += o.forms.front().size();
    std::vector<Nested> nested(1);
    nested.front() = nested_group(paths, runs, counts, source, line, column0);
    family_ = detail::resolved(*match);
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

  // The values of member paths `names`, which must all lie in one object member. `runs`
  // says how many of the names are each of the input's families, `counts` how many output
  // values go in each family's place (its hole: where the family's first field in the text
  // was); a family with no output values leaves no hole.
  Nested nested_group(const std::vector<std::string>& names, const std::vector<std::size_t>& runs,
                      const std::vector<std::size_t>& counts, const std::string& source, std::size_t line,
                      std::size_t column0) {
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
    // Each leaf's family; the first of a family in the text leaves its hole.
    std::vector<Cut> cuts;
    std::size_t k = 0, value = 0;
    for (std::size_t r = 0; r < runs.size() && k < n.leaves.size(); ++r) {
      const std::size_t start = k;
      k = std::min(k + runs[r], n.leaves.size());
      std::size_t first = start;
      for (std::size_t j = start; j < k; ++j) {
        if (n.leaves[j].begin < n.leaves[first].begin) first = j;
      }
      const bool hole = counts[r] != 0 && first < k;
      for (std::size_t j = start; j < k; ++j) {
        cuts.push_back({n.leaves[j].begin, hole && j == first ? n.holes.size() : std::string::npos});
      }
      if (hole) {
        const std::string& path = n.leaves[first].path;
        n.holes.push_back(Hole{0, value, counts[r], path.substr(0, path.rfind('.') + 1)});
        value += counts[r];
      }
    }
    const std::string_view raw = members_[n.top].raw;
    Scanner sc(raw, source, line, members_[n.top].column);
    rebuild(sc, cuts, n.text, &n.holes, 0);
    std::sort(n.holes.begin(), n.holes.end(), [](const Hole& a, const Hole& b) { return a.at < b.at; });
    if (in_top > n.leaves.size()) {  // the member holds other things: it without the values
      Scanner again(raw, source, line, members_[n.top].column);
      rebuild(again, cuts, n.rest, nullptr, 0);
    }
    return n;
  }

  // A leaf cut out of an object member's text: at `begin`; `hole` the index of the hole
  // it leaves, or npos.
  struct Cut {
    std::size_t begin;
    std::size_t hole;
  };

  // The object at sc (its text from '{') written again into `out`, compactly, without the
  // leaves of `cuts`, and where a cut leaves a hole, the hole (its place in `out`, when
  // `holes` is given; otherwise it is left out too). Every other member as written.
  void rebuild(Scanner& sc, const std::vector<Cut>& cuts, std::string& out, std::vector<Hole>* holes, int depth) {
    if (depth > kMaxDepth) sc.fail("nested too deeply");
    sc.eat('{');
    out += '{';
    bool first = true;
    auto separate = [&] {
      if (!first) out += ',';
      first = false;
    };
    sc.ws();
    if (!sc.eat('}')) {
      for (;;) {
        sc.ws();
        const std::size_t begin = sc.at();
        const std::string_view key = sc.string();
        sc.ws();
        sc.eat(':');
        sc.ws();
        const auto cut = std::find_if(cuts.begin(), cuts.end(), [&](const Cut& c) { return c.begin == begin; });
        if (cut != cuts.end()) {
          sc.skip_value();
          if (holes != nullptr && cut->hole != std::string::npos) {
            separate();
            (*holes)[cut->hole].at = out.size();
          }
        } else if (sc.peek() == '{') {
          separate();
          out.append(key).append(":");
          rebuild(sc, cuts, out, holes, depth + 1);
        } else {
          const std::size_t from = sc.at();
          sc.skip_value();
          separate();
          out.append(key).append(":").append(sc.since(from));
        }
        sc.ws();
        if (sc.eat('}')) break;
        sc.eat(',');
      }
    }
    out += '}';
  }

  struct GroupLayouts {
    Layout flat, nested;
    Layout leaf_flat, leaf_nested;  // of member paths: named by the paths
    std::map<std::size_t, Layout> mixed;  // numbers around the array at the key's place
  };
  // The number of output values of a --columns group.
  std::size_t out_count(const ColumnGroup& cg) const {
    return !cg.out.empty() ? cg.out.size() : spec_.layouts.empty() ? cg.names.size() : spec_.layouts.front().out.size();
  }

  // The output layouts of --columns group g: flat names derived from its member names (or
  // resolved from their family), or (one member holding an array) the same member, nested.
  GroupLayouts& group_layouts(std::size_t g) {
    while (group_layouts_.size() <= g) {
      const ColumnGroup& cg = spec_.groups[group_layouts_.size()];
      const std::vector<std::string> out = spec_.layouts.empty() ? cg.names : spec_.layouts.front().out;
      GroupLayouts l;
      l.flat = Layout::written(cg.out.empty() ? detail::group_output_names(cg.names, out) : cg.out);
      const std::size_t rows = out.size() == 9 ? 3U : out.size() == 16 ? 4U : 0U;
      l.nested = Layout::nested_member(cg.names, out, cg.names.front(), rows);
      l.leaf_flat = Layout::written(cg.out.empty() ? detail::group_output_names(cg.names, out) : cg.out);
      const std::string path = cg.names.front().substr(0, cg.names.front().rfind('.') + 1);
      std::vector<std::string> in_object;
      for (const std::string& o : out) in_object.push_back(path + o);
      l.leaf_nested = Layout::nested_member(cg.names, in_object, last_parts(cg.names).front(), rows);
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
    std::vector<std::string> out(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(at));
    out.insert(out.end(), middle.begin(), middle.end());
    out.insert(out.end(), names.end() - static_cast<std::ptrdiff_t>(trailing), names.end());
    Layout l = Layout::nested_member(names, std::move(out), names[at],
                                     middle.size() == 9 ? 3U : middle.size() == 16 ? 4U : 0U, at, trailing);
    return gl.mixed.emplace(at, std::move(l)).first->second;
  }

  // Flat members chosen by name (detail::match_layout): the names as they are or as tools
  // write them (qw, orientation_w, roll), resolved once for each set of keys.
  bool pick_flat(Record& rec, const std::string& source, std::size_t line, std::size_t column0) {
    keys_.clear();
    for (const Member& m : members_) keys_.push_back(m.key);
    if (keys_ != cached_keys_) {
      cached_keys_ = keys_;
      cached_ = match_keys({source, line, column0});
      if (cached_) {
        detail::check_output_names(cached_->out, keys_, cached_->fields);
        if (!cached_->exact) {
          resolved_ = detail::resolved(*cached_);
        }
      }
    }
    if (!cached_) return false;
    std::size_t first_used = members_.size();
    for (std::size_t f : cached_->fields) {
      const Member& m = members_[f];
      if (!m.scalar) not_a_value(m.key, &m, source, line, column0);
      rec.values.push_back(numbers_[m.first]);
      rec.columns.push_back(number_columns_[m.first]);
      first_used = std::min(first_used, f);
    }
    for (std::size_t n = 0; n < members_.size(); ++n) {
      if (n == first_used) rec.values_at = rec.passthrough.size();
      if (std::find(cached_->fields.begin(), cached_->fields.end(), n) != cached_->fields.end()) continue;
      rec.passthrough.push_back({members_[n].key, std::string(members_[n].raw), Field::Kind::json});
    }
    rec.layout = cached_->exact ? cached_->layout : &resolved_;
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

  // A nested layout ({"quat": [...]}, {"t": 0, "quat": [...]}): every member it names is
  // there, and holds numbers.
  bool pick_nested(Record& rec) {
    for (const Layout& l : spec_.layouts) {
      if (!l.nested) continue;
      bool all = !l.in.empty();
      for (const std::string& name : l.in) {
        const Member* m = member(name);
        all = all && m != nullptr && m->numeric;
      }
      if (!all) continue;
      rec.layout = &l;
      std::size_t first_used = members_.size();
      for (const std::string& name : l.in) {
        const Member* m = member(name);
        if (m == nullptr) continue;  // (every one was found above)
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
      return true;
    }
    return false;
  }

  void pick(Record& rec, const std::string& source, std::size_t line, std::size_t column0) {
    if (pick_flat(rec, source, line, column0)) return;
    if (pick_nested(rec)) return;
    if (pick_nested_family(rec, source, line, column0)) return;
    // A nested layout's member that is an array, but not of numbers (ragged rows): why.
    for (const Layout& l : spec_.layouts) {
      for (const std::string& name : l.nested ? l.in : std::vector<std::string>{}) {
        const Member* m = member(name);
        if (m == nullptr || m->numeric || !m->raw.starts_with('[')) continue;
        Scanner sc(m->raw, source, line, m->column);
        std::vector<double> values;
        std::vector<std::size_t> columns;
        if (!sc.numbers(values, columns)) sc.fail_at_stop();
      }
    }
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
    keys_.clear();
    for (const Member& m : members_) keys_.push_back(m.key);
    const std::string hint = detail::names_hint(spec_, keys_);
    if (!hint.empty()) throw InputError({source, line, column0}, hint + "; found " + joined(keys_));
    throw InputError({source, line, column0},
                     "the object names no rotation fields: expected " + detail::expected_names(spec_) + " (or --columns)");
  }

  const InputSpec& spec_;
  std::optional<detail::PositionPicker> positions_;  // --columns by position
  std::deque<GroupLayouts> group_layouts_;           // --columns by name
  Layout family_;                                    // the layout of pick_nested_family's last match
  std::vector<std::string> keys_;
  std::vector<std::string> cached_keys_;             // pick_flat's last keys ...
  std::optional<detail::LayoutMatch> cached_;        // ... their match ...
  Layout resolved_;                                  // ... and its output names
  std::vector<Member> members_;
  std::vector<double> numbers_;
  std::vector<std::size_t> number_columns_;
};

class JsonlReader : public Reader {
 public:
  JsonlReader(LineInput& in, const InputSpec& spec) : in_(&in), parser_(spec) {}

  bool next(Record& rec) override {
    std::string_view line;
    while (in_->next(line)) {
      if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
      parser_.parse(line, in_->name(), in_->line_number(), 1, rec);
      return true;
    }
    return false;
  }

  std::unique_ptr<Reader> fork(LineInput& in) const override {
    auto r = std::make_unique<JsonlReader>(*this);
    r->in_ = &in;
    return r;
  }

  // A record a line.
  std::size_t record_end(std::string_view bytes) const override {
    const std::size_t nl = bytes.rfind('\n');
    return nl == std::string_view::npos ? 0 : nl + 1;
  }

 private:
  LineInput* in_;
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
    // (Rows of one length: [[0,-1],[0,1,0,0],[0,0,1]] is no matrix, whatever its total.)
    bool rows_alike = true;
    for (const Record& r : pending_) rows_alike = rows_alike && r.values.size() == pending_.front().values.size();
    if (state_ == State::done && !pending_error_ && all_positional && rows_alike && accepts_(total)) {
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

}  // namespace

std::unique_ptr<Reader> make_jsonl_reader(LineInput& in, const InputSpec& spec) {
  return std::make_unique<JsonlReader>(in, spec);
}
std::unique_ptr<Reader> make_json_reader(LineInput& in, const InputSpec& spec) {
  return std::make_unique<JsonDocumentReader>(in, spec);
}

}  // namespace orient::io
