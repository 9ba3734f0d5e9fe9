#include "io/fields.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace orient::io::detail {

PositionPicker::PositionPicker(std::vector<ColumnGroup> groups, std::vector<const Layout*> layouts) {
  std::vector<std::size_t> order(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) order[g] = g;
  auto first = [&](std::size_t g) {
    return *std::min_element(groups[g].positions.begin(), groups[g].positions.end()) - 1;
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return first(a) < first(b); });
  order_ = order;
  for (std::size_t g : order) {
    first_.push_back(first(g));
    if (!layouts.empty()) layouts_.push_back(layouts[g]);
    groups_.push_back(std::move(groups[g]));
  }
}

std::vector<std::string> group_output_names(const std::vector<std::string>& input,
                                            const std::vector<std::string>& out) {
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  std::string prefix = input.empty() ? std::string() : input.front();
  std::string suffix = prefix;
  for (const std::string& name : input) {
    std::size_t p = 0;
    while (p < prefix.size() && p < name.size() && prefix[p] == name[p]) ++p;
    prefix.resize(p);
    std::size_t s = 0;
    while (s < suffix.size() && s < name.size() &&
           suffix[suffix.size() - 1 - s] == name[name.size() - 1 - s]) {
      ++s;
    }
    suffix.erase(0, suffix.size() - s);
  }
  if (input.size() < 2) {  // one field: its whole name is no prefix
    prefix.clear();
    suffix.clear();
  }
  while (!prefix.empty() && letter(prefix.back())) prefix.pop_back();
  while (!suffix.empty() && letter(suffix.front())) suffix.erase(0, 1);
  std::vector<std::string> names;
  for (const std::string& o : out) names.push_back(prefix + o + suffix);
  return names;
}

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

// "q_RS_w []" -> "q_rs_w": lower case, a unit in brackets and the spaces before it removed.
std::string family_key(std::string_view name) {
  const std::size_t bracket = name.find('[');
  if (bracket != std::string_view::npos && name.back() == ']') name = name.substr(0, bracket);
  while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
  return lower(name);
}

// A time unit's spellings in names, and the unit (core/times' names).
struct UnitWord {
  std::string_view word, unit;
};
constexpr UnitWord kTimeUnitWords[] = {
    {"s", "s"},       {"sec", "s"},         {"secs", "s"},         {"second", "s"},        {"seconds", "s"},
    {"ms", "ms"},     {"msec", "ms"},       {"millisecond", "ms"}, {"milliseconds", "ms"}, {"us", "us"},
    {"\u00b5s", "us"}, {"usec", "us"},     {"microsecond", "us"}, {"microseconds", "us"}, {"ns", "ns"},
    {"nsec", "ns"},   {"nanosecond", "ns"}, {"nanoseconds", "ns"},
};

// Where the unit written in a name starts (a bracket, a parenthesis, an underscore), and
// the unit; npos and empty when there is none.
std::pair<std::size_t, std::string_view> unit_part(std::string_view name) {
  const std::string_view n = trim(name);
  auto unit_of = [](std::string_view word) -> std::string_view {
    const std::string w = lower(trim(word));
    for (const UnitWord& u : kTimeUnitWords) {
      if (w == u.word) return u.unit;
    }
    return {};
  };
  if (!n.empty() && (n.back() == ']' || n.back() == ')')) {
    const std::size_t at = n.rfind(n.back() == ']' ? '[' : '(');
    if (at == std::string_view::npos) return {std::string_view::npos, {}};
    const std::string_view unit = unit_of(n.substr(at + 1, n.size() - at - 2));
    return unit.empty() ? std::pair{std::string_view::npos, std::string_view{}} : std::pair{at, unit};
  }
  const std::size_t at = n.rfind('_');
  if (at == std::string_view::npos || at == 0) return {std::string_view::npos, {}};
  const std::string_view unit = unit_of(n.substr(at + 1));
  return unit.empty() ? std::pair{std::string_view::npos, std::string_view{}} : std::pair{at, unit};
}

bool separator(char c) {
  return c == '.' || c == '_' || c == ' ';
}

// A prefix that says its x y z are a position: none, or one with a word for it
// (pos_, position., p_RS_R_, translation_, t_).
bool says_position(std::string_view prefix) {
  if (prefix.empty()) return true;
  static constexpr std::string_view kWords[] = {"p", "pos", "position", "t", "trans", "translation", "location", "loc"};
  std::size_t at = 0;
  while (at < prefix.size()) {
    std::size_t end = at;
    while (end < prefix.size() && !separator(prefix[end])) ++end;
    const std::string_view word = prefix.substr(at, end - at);
    for (std::string_view w : kWords) {
      if (word == w) return true;
    }
    at = end + 1;
  }
  return false;
}

// A way the names hold a family: the prefix and form, and the field of each name.
struct Candidate {
  std::string prefix;
  std::size_t form = 0;
  std::vector<std::size_t> fields;
  bool exact = false;  // the first form's names as they are, no prefix
};

std::vector<Candidate> candidates(const Family& f, const std::vector<std::string>& names,
                                  const std::vector<std::string>& keys) {
  std::vector<Candidate> out;
  if (f.position != 0) {
    if (f.position <= names.size()) out.push_back({"", 0, {f.position - 1}, true});
    return out;
  }
  for (std::size_t k = 0; k < f.forms.size(); ++k) {
    const std::vector<std::string>& form = f.forms[k];
    std::vector<Candidate> found;  // one per prefix
    for (std::size_t i = 0; i < form.size(); ++i) {
      const std::string fk = family_key(form[i]);
      for (std::size_t n = 0; n < keys.size(); ++n) {
        const std::string& key = keys[n];
        std::string prefix;
        if (!f.prefixed) {
          // (a time's name may carry its unit: timestamp_ns is timestamp)
          if (key != fk && (f.role != Family::Role::time || family_key(without_time_unit(names[n])) != fk)) continue;
        } else {
          if (key.size() < fk.size() || key.compare(key.size() - fk.size(), fk.size(), fk) != 0) continue;
          prefix = key.substr(0, key.size() - fk.size());
          if (!prefix.empty() && !separator(prefix.back())) continue;
        }
        auto it = std::find_if(found.begin(), found.end(), [&](const Candidate& c) { return c.prefix == prefix; });
        if (it == found.end()) {
          found.push_back({prefix, k, std::vector<std::size_t>(form.size(), names.size()), false});
          it = found.end() - 1;
        }
        if (it->fields[i] == names.size()) it->fields[i] = n;
      }
    }
    for (Candidate& c : found) {
      if (std::find(c.fields.begin(), c.fields.end(), names.size()) != c.fields.end()) continue;
      c.exact = k == 0 && c.prefix.empty();
      for (std::size_t i = 0; c.exact && i < form.size(); ++i) c.exact = names[c.fields[i]] == form[i];
      out.push_back(std::move(c));
    }
  }
  return out;
}

bool overlaps(const Candidate& c, const std::vector<bool>& used) {
  return std::any_of(c.fields.begin(), c.fields.end(), [&](std::size_t f) { return used[f]; });
}

std::size_t common_length(std::string_view a, std::string_view b) {
  std::size_t n = 0;
  while (n < a.size() && n < b.size() && a[n] == b[n]) ++n;
  return n;
}

std::string columns_of(const Candidate& c, const std::vector<std::string>& names) {
  std::string cols;
  for (std::size_t f : c.fields) cols += (cols.empty() ? "" : ",") + names[f];
  return cols;
}

// The candidate of each family of flat layout `l` in `names`, or false when a family is
// not held. Rotations are chosen first, then positions (nearest the rotation), then the rest.
bool resolve(const Layout& l, const std::vector<std::string>& names, const std::vector<std::string>& keys,
             std::vector<Candidate>& chosen) {
  chosen.assign(l.families.size(), Candidate{});
  std::vector<bool> used(names.size(), false);
  std::string rotation_prefix;
  for (Family::Role role : {Family::Role::rotation, Family::Role::position, Family::Role::time, Family::Role::value}) {
    for (std::size_t k = 0; k < l.families.size(); ++k) {
      const Family& f = l.families[k];
      if (f.role != role) continue;
      std::vector<Candidate> all = candidates(f, names, keys), free;
      for (Candidate& c : all) {
        const bool bare_axes = role == Family::Role::position && f.forms[c.form].front() == "x";
        if (!overlaps(c, used) && (!bare_axes || says_position(c.prefix))) free.push_back(std::move(c));
      }
      if (free.empty()) return false;
      if (free.size() > 1) {
        const auto exact = std::count_if(free.begin(), free.end(), [](const Candidate& c) { return c.exact; });
        if (exact == 1) {
          free.erase(std::remove_if(free.begin(), free.end(), [](const Candidate& c) { return !c.exact; }), free.end());
        } else if (role == Family::Role::time) {  // the first of its forms that is there (time before frame)
          std::size_t best = free.front().form;
          for (const Candidate& c : free) best = std::min(best, c.form);
          free.erase(std::remove_if(free.begin(), free.end(), [&](const Candidate& c) { return c.form != best; }), free.end());
        } else if (role == Family::Role::position) {  // the nearest the rotation's prefix
          std::size_t best = 0, count = 0;
          for (const Candidate& c : free) best = std::max(best, common_length(c.prefix, rotation_prefix));
          for (const Candidate& c : free) count += common_length(c.prefix, rotation_prefix) == best ? 1U : 0U;
          if (count == 1) {
            free.erase(std::remove_if(free.begin(), free.end(),
                                      [&](const Candidate& c) { return common_length(c.prefix, rotation_prefix) != best; }),
                       free.end());
          }
        }
      }
      if (free.size() > 1) {
        std::string options;
        for (const Candidate& c : free) options += (options.empty() ? "--columns " : ", or --columns ") + columns_of(c, names);
        throw InvalidNames("the names hold " + std::to_string(free.size()) + " sets of " +
                           (role == Family::Role::position   ? "position"
                            : role == Family::Role::rotation ? "rotation"
                            : role == Family::Role::time     ? "time"
                                                             : "the same") +
                           " fields; say which with " + options);
      }
      for (std::size_t field : free.front().fields) used[field] = true;
      if (role == Family::Role::rotation && rotation_prefix.empty()) rotation_prefix = free.front().prefix;
      chosen[k] = std::move(free.front());
    }
  }
  return true;
}

}  // namespace

std::string written_time_unit(std::string_view name) {
  if (const auto [at, unit] = unit_part(name); at != std::string_view::npos) return std::string(unit);
  const std::string n = lower(trim(name));
  if (n == "frame" || n == "frames") return "frames";
  if (n == "%time") return "ns";  // rostopic echo -p: the receipt time in nanoseconds
  return {};
}

std::string_view without_time_unit(std::string_view name) {
  const std::size_t at = unit_part(name).first;
  return at == std::string_view::npos ? name : trim(trim(name).substr(0, at));
}

Layout resolved(const LayoutMatch& m) {
  Layout l = *m.layout;
  l.out = m.out;
  l.time_unit = m.time_unit;
  return l;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

const std::string* repeated_name(const std::vector<std::string>& names) {
  for (std::size_t a = 1; a < names.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) {
      if (names[a] == names[b] && !names[a].empty()) return &names[a];
    }
  }
  return nullptr;
}

std::optional<LayoutMatch> match_layout(const InputSpec& spec, const std::vector<std::string>& names, bool every) {
  std::vector<std::string> keys;
  for (const std::string& n : names) keys.push_back(family_key(n));
  std::vector<Candidate> chosen;
  for (const Layout& l : spec.layouts) {
    if (l.nested || l.families.empty()) continue;
    if (!resolve(l, names, keys, chosen)) continue;
    LayoutMatch m{&l, {}, {}, true, {}};
    for (const Candidate& c : chosen) {
      m.fields.insert(m.fields.end(), c.fields.begin(), c.fields.end());
      m.exact = m.exact && c.exact;
    }
    if (every && m.fields.size() != names.size()) continue;
    for (std::size_t k = 0; k < l.families.size(); ++k) {
      if (l.families[k].role == Family::Role::time) m.time_unit = written_time_unit(names[chosen[k].fields.front()]);
    }
    for (const OutNames& o : l.outs) {
      if (o.source < 0) {
        m.out.insert(m.out.end(), o.forms.front().begin(), o.forms.front().end());
        continue;
      }
      const Candidate& c = chosen[static_cast<std::size_t>(o.source)];
      std::vector<std::string> matched;
      for (std::size_t f : c.fields) matched.push_back(names[f]);
      // The same names out as in (a position, a time, a rotation kept as it is): as the
      // input spells them; else the output's, under the input's prefix and unit.
      // The spelling matched is kept when the output is the same kind of thing (the same
      // names, in another order: a quaternion written scalar-last); forms of other kinds
      // do not correspond (qw qx qy qz read, alpha beta gamma written).
      const std::vector<std::string>& in = l.families[static_cast<std::size_t>(o.source)].forms.front();
      const bool same_kind = c.form < o.forms.size() && std::is_permutation(in.begin(), in.end(), o.forms.front().begin(), o.forms.front().end());
      const std::vector<std::string> out =
          l.families[static_cast<std::size_t>(o.source)].forms == o.forms
              ? matched
              : group_output_names(matched, same_kind ? o.forms[c.form] : o.forms.front());
      m.out.insert(m.out.end(), out.begin(), out.end());
    }
    m.exact = m.exact && m.out == l.out && m.time_unit.empty();
    return m;
  }
  return std::nullopt;
}

std::string names_hint(const InputSpec& spec, const std::vector<std::string>& names) {
  std::vector<std::string> keys;
  for (const std::string& n : names) keys.push_back(family_key(n));
  std::vector<Candidate> chosen;
  for (const Hint& h : spec.hints) {
    try {
      if (resolve(h.layout, names, keys, chosen)) return h.advice;
    } catch (const InvalidNames&) {
      return h.advice;
    }
  }
  return {};
}

void check_output_names(const std::vector<std::string>& out, const std::vector<std::string>& names,
                        const std::vector<std::size_t>& used) {
  for (std::size_t a = 0; a < out.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) {
      if (out[a] == out[b]) throw NameError("the output would name two fields " + out[a]);
    }
    for (std::size_t n = 0; n < names.size(); ++n) {
      if (names[n] == out[a] && std::find(used.begin(), used.end(), n) == used.end()) {
        throw NameError("the output field " + out[a] + " is also a field of the input, passed through: "
                        "give the output other names (--to-columns)");
      }
    }
  }
}

std::string columns_example(const InputSpec& spec, const std::vector<std::string>& names) {
  const std::size_t k = spec.layouts.empty() ? 0 : spec.layouts.front().in.size();
  if (k == 0 || names.size() < k || spec.layouts.front().nested) return {};
  std::string cols;
  for (std::size_t n = names.size() - k; n < names.size(); ++n) cols += (cols.empty() ? "" : ",") + names[n];
  return " (for example --columns " + cols + ", the last " + std::to_string(k) + " fields, in the order the values are taken)";
}

std::string expected_names(const InputSpec& spec) {
  std::string s;
  for (const Layout& l : spec.layouts) {
    if (!s.empty()) s += " or ";
    for (std::size_t n = 0; n < l.in.size(); ++n) s += (n == 0 ? "" : ",") + l.in[n];
  }
  return s;
}

void append_csv_field(std::string& out, std::string_view text, char delimiter) {
  const bool quote = text.find_first_of("\"\r\n") != std::string_view::npos ||
                     text.find(delimiter) != std::string_view::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!quote) {
    out.append(text);
    return;
  }
  out += '"';
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

std::string csv_unquote(std::string_view raw) {
  if (raw.size() < 2 || raw.front() != '"' || raw.back() != '"') return std::string(raw);
  std::string s;
  for (std::size_t n = 1; n + 1 < raw.size(); ++n) {
    s += raw[n];
    if (raw[n] == '"' && n + 2 < raw.size() && raw[n + 1] == '"') ++n;
  }
  return s;
}

void append_json_string(std::string& out, std::string_view text) {
  if (is_plain_json_string(text)) {
    out += '"';
    out.append(text);
    out += '"';
    return;
  }
  out += nlohmann::json(std::string(text)).dump(-1, ' ', false,
                                                nlohmann::json::error_handler_t::replace);
}

std::size_t json_number_end(std::string_view t, std::size_t i) {
  const char* const begin = t.data();
  const char* const end = begin + t.size();
  const char* p = begin + i;
  auto digit = [&] { return p < end && static_cast<unsigned>(*p - '0') < 10; };
  auto digits = [&] {  // one or more
    if (!digit()) return false;
    do ++p; while (digit());
    return true;
  };
  if (p < end && *p == '-') ++p;
  if (p < end && *p == '0') {
    ++p;
  } else if (!digits()) {
    return i;
  }
  if (const char* point = p; p < end && *p == '.') {
    ++p;
    if (!digits()) return static_cast<std::size_t>(point - begin);
  }
  if (const char* e = p; p < end && (*p == 'e' || *p == 'E')) {
    ++p;
    if (p < end && (*p == '+' || *p == '-')) ++p;
    if (!digits()) return static_cast<std::size_t>(e - begin);
  }
  return static_cast<std::size_t>(p - begin);
}

bool is_json_number(std::string_view t) { return !t.empty() && json_number_end(t, 0) == t.size(); }

std::size_t utf8_sequence(std::string_view s, std::size_t i) {
  auto byte = [&](std::size_t k) {
    return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0U;
  };
  const unsigned c = byte(0);
  if (c < 0x80) return i < s.size() ? 1 : 0;
  auto cont = [&](std::size_t k) { return (byte(k) & 0xC0U) == 0x80U; };
  // Second-byte ranges that exclude overlong forms, surrogates and values past U+10FFFF.
  if (c >= 0xC2 && c <= 0xDF) return cont(1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    const unsigned lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
    return byte(1) >= lo && byte(1) <= hi && cont(2) ? 3 : 0;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    const unsigned lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
    return byte(1) >= lo && byte(1) <= hi && cont(2) && cont(3) ? 4 : 0;
  }
  return 0;
}

bool is_valid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    if (static_cast<unsigned char>(s[i]) < 0x80) {
      ++i;
      continue;
    }
    const std::size_t n = utf8_sequence(s, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::string json_to_text(std::string_view raw) {
  if (raw.empty() || raw.front() != '"') return std::string(raw);
  if (raw.find('\\') == std::string_view::npos) return std::string(raw.substr(1, raw.size() - 2));
  return nlohmann::json::parse(raw).get<std::string>();
}

std::string field_text(const Field& f) {
  switch (f.kind) {
    case Field::Kind::csv: return csv_unquote(f.text);
    case Field::Kind::json: return json_to_text(f.text);
    case Field::Kind::text: break;
  }
  return f.text;
}

}  // namespace orient::io::detail

namespace orient::io {

Family Family::named(std::string name, Role role) {
  Family f;
  f.forms = {{std::move(name)}};
  f.role = role;
  f.prefixed = false;
  return f;
}

Layout Layout::flat(std::vector<Family> families, std::vector<OutNames> outs) {
  Layout l;
  for (const Family& f : families) l.in.insert(l.in.end(), f.forms.front().begin(), f.forms.front().end());
  for (const OutNames& o : outs) l.out.insert(l.out.end(), o.forms.front().begin(), o.forms.front().end());
  l.families = std::move(families);
  l.outs = std::move(outs);
  return l;
}

Layout Layout::written(std::vector<std::string> out) {
  Layout l;
  l.in = out;
  l.outs = {OutNames{{out}, -1}};
  l.out = std::move(out);
  return l;
}

Layout Layout::time_apart() const {
  Layout l = *this;
  if (!l.out.empty()) l.out.erase(l.out.begin());
  if (l.nested && l.leading > 0) --l.leading;
  return l;
}

Layout Layout::nested_member(std::vector<std::string> members, std::vector<std::string> out,
                             std::string nested_out, std::size_t group, std::size_t leading, std::size_t trailing) {
  Layout l;
  l.in = std::move(members);
  l.outs = {OutNames{{out}, -1}};
  l.out = std::move(out);
  l.nested = true;
  l.nested_out = std::move(nested_out);
  l.group = group;
  l.leading = leading;
  l.trailing = trailing;
  return l;
}

void resolve_columns(InputSpec& spec) {
  auto joined = [](const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ",") + n;
    return s;
  };
  for (ColumnGroup& g : spec.groups) {
    if (g.names.empty()) continue;
    if (const std::string* twice = detail::repeated_name(g.names)) {
      throw NameError("--columns " + joined(g.names) + ": " + *twice + " is given twice");
    }
    std::optional<detail::LayoutMatch> m;
    try {
      m = detail::match_layout(spec, g.names, true);
    } catch (const detail::InvalidNames& e) {
      throw NameError("--columns " + joined(g.names) + ": " + e.what());
    }
    if (m) {  // a family of the command's: by name, in the command's order
      std::vector<std::string> ordered;
      for (std::size_t f : m->fields) ordered.push_back(g.names[f]);
      g.names = std::move(ordered);
      g.out = m->out;
      continue;
    }
    const std::string hint = detail::names_hint(spec, g.names);
    if (!hint.empty()) throw NameError("--columns " + joined(g.names) + ": " + hint);
  }
}

}  // namespace orient::io
