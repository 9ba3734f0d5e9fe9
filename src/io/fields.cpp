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

// "q_RS_w []" -> "q_rs_w": lower case, a unit in brackets and the spaces before it removed.
std::string family_key(std::string_view name) {
  const std::size_t bracket = name.find('[');
  if (bracket != std::string_view::npos && name.back() == ']') name = name.substr(0, bracket);
  while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
  std::string key(name);
  for (char& c : key) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return key;
}

}  // namespace

std::optional<LayoutMatch> match_layout(const InputSpec& spec, const std::vector<std::string>& names) {
  for (const Layout& l : spec.layouts) {  // the names as they are: today's fast answer
    if (l.nested || l.in.empty()) continue;
    LayoutMatch m{&l, {}, true, l.in};
    for (const std::string& name : l.in) {
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end()) break;
      m.fields.push_back(static_cast<std::size_t>(it - names.begin()));
    }
    if (m.fields.size() == l.in.size()) return m;
  }
  std::vector<std::string> keys;
  for (const std::string& n : names) keys.push_back(family_key(n));
  for (const Layout& l : spec.layouts) {
    if (l.nested || l.in.empty()) continue;
    // prefix -> the field of each layout name under it (names.size() when none yet)
    std::vector<std::pair<std::string, std::vector<std::size_t>>> prefixes;
    for (std::size_t f = 0; f < keys.size(); ++f) {
      for (std::size_t i = 0; i < l.in.size(); ++i) {
        std::vector<std::string> forms = {family_key(l.in[i])};
        if (i < l.aliases.size()) forms.insert(forms.end(), l.aliases[i].begin(), l.aliases[i].end());
        for (const std::string& form : forms) {
          const std::string& k = keys[f];
          if (k.size() < form.size() || k.compare(k.size() - form.size(), form.size(), form) != 0) continue;
          const std::string prefix = k.substr(0, k.size() - form.size());
          if (!prefix.empty() && prefix.back() != '.' && prefix.back() != '_' && prefix.back() != ' ') continue;
          auto it = std::find_if(prefixes.begin(), prefixes.end(), [&](const auto& p) { return p.first == prefix; });
          if (it == prefixes.end()) {
            prefixes.push_back({prefix, std::vector<std::size_t>(l.in.size(), names.size())});
            it = prefixes.end() - 1;
          }
          if (it->second[i] == names.size()) it->second[i] = f;
        }
      }
    }
    std::vector<const std::vector<std::size_t>*> complete;
    for (const auto& p : prefixes) {
      if (std::find(p.second.begin(), p.second.end(), names.size()) == p.second.end()) complete.push_back(&p.second);
    }
    if (complete.empty()) continue;
    if (complete.size() > 1) {
      std::string options;
      for (const auto* c : complete) {
        std::string cols;
        for (std::size_t f : *c) cols += (cols.empty() ? "" : ",") + names[f];
        options += (options.empty() ? "--columns " : ", or --columns ") + cols;
      }
      throw InvalidNames("the names hold " + std::to_string(complete.size()) +
                         " sets of rotation fields; say which with " + options);
    }
    LayoutMatch m{&l, *complete.front(), false, {}};
    for (std::size_t f : m.fields) m.matched.push_back(names[f]);
    return m;
  }
  return std::nullopt;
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
  bool plain = true;
  for (char c : text) {
    plain = plain && c != '"' && c != '\\' && static_cast<unsigned char>(c) >= 0x20;
  }
  if (plain) {
    out += '"';
    out.append(text);
    out += '"';
    return;
  }
  out += nlohmann::json(std::string(text)).dump(-1, ' ', false,
                                                nlohmann::json::error_handler_t::replace);
}

bool is_json_number(std::string_view t) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t from = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    return i > from;
  };
  if (i < t.size() && t[i] == '-') ++i;
  if (i < t.size() && t[i] == '0') {
    ++i;
  } else if (!digits()) {
    return false;
  }
  if (i < t.size() && t[i] == '.') {
    ++i;
    if (!digits()) return false;
  }
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == t.size();
}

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
