// Helpers shared by the CSV and JSON readers and writers (not part of the io interface).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/format.hpp"

namespace orient::io::detail {

/// The --columns groups of a record by position: which fields hold each group's values,
/// and where each group's output goes among the others. Built once per stream (a CSV
/// header's names are resolved to positions first); pick() runs per record.
class PositionPicker {
 public:
  /// `groups` by position (1-based), each non-empty, not overlapping; `layouts[g]` names group g's output
  /// (nullptr: positional), or empty for none at all.
  PositionPicker(std::vector<ColumnGroup> groups, std::vector<const Layout*> layouts);

  /// For a record of `n` fields: value(i) appends field i (0-based) to rec.values and
  /// rec.columns, raw(i) returns it as a pass-through Field, beyond(p) throws for a
  /// position past the end.
  template <class Value, class Raw, class Beyond>
  void pick(std::size_t n, Record& rec, Value value, Raw raw, Beyond beyond) {
    owner_.assign(n, -1);
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      for (std::size_t p : groups_[g].positions) {
        if (p > n) beyond(p);
        owner_[p - 1] = static_cast<int>(g);
      }
    }
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      Group out;
      out.first = rec.values.size();
      out.layout = layouts_.empty() ? nullptr : layouts_[g];
      for (std::size_t p : groups_[g].positions) value(p - 1);  // (a JSON member: several)
      out.count = rec.values.size() - out.first;
      rec.groups.push_back(out);
    }
    std::size_t g = 0;
    for (std::size_t i = 0; i < n; ++i) {
      for (; g < groups_.size() && first_[g] == i; ++g) rec.groups[g].at = rec.passthrough.size();
      if (owner_[i] < 0) rec.passthrough.push_back(raw(i));
    }
  }

  const std::vector<ColumnGroup>& groups() const { return groups_; }
  /// The index in the constructor's `groups` of each of groups(), which are in the order
  /// of their first field.
  const std::vector<std::size_t>& order() const { return order_; }

 private:
  std::vector<ColumnGroup> groups_;       // in the order of their first field
  std::vector<std::size_t> order_;
  std::vector<const Layout*> layouts_;
  std::vector<std::size_t> first_;        // 0-based first field of each group
  std::vector<int> owner_;                // per field: its group, or -1 (scratch)
};

/// Whether any of `groups` names its fields (rather than giving positions).
inline bool any_names(const std::vector<ColumnGroup>& groups) {
  for (const ColumnGroup& g : groups) {
    if (!g.names.empty()) return true;
  }
  return false;
}

/// The output names of a group whose input fields are `input` (w1 x1 y1 z1, or
/// field.orientation.x ...), for a command whose output names are `out`: the input
/// names' common prefix (ending in a non-letter) and suffix (starting with one) around
/// each output name, so that the output stays where and what the input was
/// (field.orientation.alpha, alpha1).
std::vector<std::string> group_output_names(const std::vector<std::string>& input,
                                            const std::vector<std::string>& out);

/// The fields of a record's names that hold a layout's values.
struct LayoutMatch {
  const Layout* layout = nullptr;
  std::vector<std::size_t> fields;  // per value, in the layout's order: its field in `names`
  /// The output names: layout->out when `exact`, else each OutNames resolved against the
  /// family it keeps the prefix and spelling of.
  std::vector<std::string> out;
  bool exact = true;                // the layout's own names, as they are (and no time unit)
  std::string time_unit;            // the time field's unit, from its name (written_time_unit)
};

/// `s` without the spaces and tabs around it (a CSV field, a name).
std::string_view trim(std::string_view s);

/// The layout a reader gives records of a match that is not exact: the layout with the
/// match's output names and time unit.
Layout resolved(const LayoutMatch& m);

/// The unit a time field's name says it counts, decided once for every reader: a unit in
/// brackets or parentheses ("#timestamp [ns]", "t[s]", "time (ms)") or after an underscore
/// ("timestamp_ns", "t_us"): s, sec, ms, msec, us, µs, usec, ns, nsec and the words
/// (seconds, nanoseconds ...); "frames" for a field named frame (a frame number);
/// ROS's rostopic echo -p "%time" counts nanoseconds. Empty when the name says nothing.
std::string written_time_unit(std::string_view name);

/// The name without the unit written_time_unit read from it ("timestamp_ns" -> "timestamp").
std::string_view without_time_unit(std::string_view name);

/// Which flat layout of `spec` the field names `names` hold (a CSV header, a JSON object's
/// keys, the names given to --columns): the first each of whose families is there (see
/// Family), preferring the names as they are. A family is held when every name of one of
/// its forms is there under one prefix; of several, a position's is the one whose prefix
/// says position (empty, pos, position, p, t, translation: x y z, p_RS_R_x [m],
/// field.pose.position.x) nearest the rotation's. nullopt when no layout is held; throws
/// InvalidNames when a family is held more than once (two prefixes), naming the
/// --columns of each, and NameError when a name the layout reads is there twice.
/// With `every`, a layout matches only when it uses every one of `names` (--columns).
std::optional<LayoutMatch> match_layout(const InputSpec& spec, const std::vector<std::string>& names,
                                        bool every = false);

/// The advice of the first of spec.hints whose layout `names` hold, or empty: names that
/// a flag would read ("x y z name the angles about x, y and z: give --xyz-angles").
std::string names_hint(const InputSpec& spec, const std::vector<std::string>& names);

/// Throws NameError when an output name is also a pass-through field's (`names` minus
/// the `used` fields) or two output names are one: the output would name two fields alike.
void check_output_names(const std::vector<std::string>& out, const std::vector<std::string>& names,
                        const std::vector<std::size_t>& used);

/// The first name given twice in `names` (a CSV header, a JSON object's keys), or
/// nullptr: which of two fields of one name is meant cannot be known, so readers refuse it.
const std::string* repeated_name(const std::vector<std::string>& names);

/// Names that hold a rotation more than once: the message says which --columns to give.
class InvalidNames : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// " (for example --columns c,d,e,f, the last 4 fields)": a --columns that would give the
/// command as many values as its first layout takes, from the names of a record that
/// matched none; empty when there are too few.
std::string columns_example(const InputSpec& spec, const std::vector<std::string>& names);

/// "w,x,y,z or quat": what a named record must hold, for messages.
std::string expected_names(const InputSpec& spec);

/// A CSV field as written: quoted when it holds the delimiter, a quote, a line break, or
/// leading or trailing spaces.
void append_csv_field(std::string& out, std::string_view text, char delimiter = ',');

/// The text of a raw CSV field: quotes removed, "" read as ".
std::string csv_unquote(std::string_view raw);

/// A JSON string literal of `text` (escaped as needed).
void append_json_string(std::string& out, std::string_view text);
/// Whether append_json_string writes `text` as it is between quotes: no '"', no '\\', no
/// control character.
inline bool is_plain_json_string(std::string_view text) {
  bool plain = true;
  for (char c : text) plain = plain && c != '"' && c != '\\' && static_cast<unsigned char>(c) >= 0x20;
  return plain;
}

/// Whether `text` is a JSON number as it stands (so it can be written unquoted).
bool is_json_number(std::string_view text);

/// The end of the longest JSON number (RFC 8259: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?)
/// that starts at text[i]; i itself when none does.
std::size_t json_number_end(std::string_view text, std::size_t i);

/// The length (1 to 4) of the valid UTF-8 sequence starting at s[i], or 0 if none does:
/// no overlong forms, no surrogates, nothing past U+10FFFF (RFC 3629).
std::size_t utf8_sequence(std::string_view s, std::size_t i);

/// Whether all of `s` is valid UTF-8.
bool is_valid_utf8(std::string_view s);

/// The text of a raw JSON value as a CSV field: strings unescaped, others as written.
std::string json_to_text(std::string_view raw);

/// The plain text of a pass-through field of any kind: a CSV field unquoted, a JSON
/// string unescaped (other JSON values as written), a text token as it is.
std::string field_text(const Field& f);

}  // namespace orient::io::detail
