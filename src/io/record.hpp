// A record: the numbers of one input record, where each came from, and its shape (field
// names, pass-through fields) so that a writer can give the output the input's shape.
//
// Readers of every format fill a Record; writers take one with the output values. A
// command only maps values to values.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "io/errors.hpp"

namespace orient::io {

/// One of several representations written together (--to all): its member name in JSON,
/// its number of values (rows of a matrix), and its label in text.
struct Part {
  std::string name;
  std::size_t count = 0;
  std::size_t rows = 0;
  std::string label;
};

/// A family of fields read by name: the names of some of a command's values (a rotation's,
/// a position's, a time), in the command's order, in each spelling tools use. A record's
/// names hold the family when every name of one spelling (form) is there under one prefix,
/// never a mix: w x y z, or qw qx qy qz, or field.orientation.w ..., or q_RS_w [] ...
struct Family {
  enum class Role { rotation, position, time, value };
  std::vector<std::vector<std::string>> forms;  // forms[0]: orient's own names
  Role role = Role::rotation;
  /// A prefix ending in '.', '_' or ' ' ("field.pose.orientation.", "q_RS_") and a unit in
  /// brackets ("[m]") allowed, case ignored; otherwise the name alone, its case and unit
  /// ignored (a time: t, "timestamp [ns]"; a --lerp field).
  bool prefixed = true;
  /// Not 0: the field at this 1-based position of the record, whatever its name
  /// (--time-column 1).
  std::size_t position = 0;

  /// A field of one name (a weight, a --lerp field, a time given by name).
  static Family named(std::string name, Role role = Role::value);
};

/// The names of some of a command's output values: `forms` as Family::forms, for the
/// output's conventions. With a `source` (an index into the layout's families), the names
/// keep that family's prefix and unit, and its spelling when forms has the one it matched
/// (a quaternion read as qw qx qy qz is written so); otherwise forms[0] as they are.
struct OutNames {
  std::vector<std::vector<std::string>> forms;
  int source = -1;
};

/// How a command's values are named in a record with named fields (a CSV header, a JSON
/// object). A flat layout reads `families` (in the order the command takes their values)
/// and writes `outs`; `in` and `out` are their first forms, flat (in messages, and `out`
/// as written once a reader has resolved the names a record has). A nested layout instead
/// has one member holding the values as an array ({"quat": [...]}): `in` names the members
/// read, `out` the output values in flat formats, and it writes them as one member
/// `nested_out`, in inner arrays of `group` values (matrix rows) when group is not 0.
struct Layout {
  std::vector<Family> families;
  std::vector<OutNames> outs;
  std::vector<std::string> in;
  std::vector<std::string> out;
  bool nested = false;
  std::string nested_out;
  std::size_t group = 0;
  /// A nested layout written flat under the `out` names (--to-columns).
  bool flat_out = false;
  /// A nested layout's first `leading` values are members of their own, named out[0...],
  /// before the nested member ({"t": 0.5, "quat": [...]}: interp's time, or the numbers
  /// before the array member of a --columns group such as time,orientation).
  std::size_t leading = 0;
  /// ... and its last `trailing` values members after it, named by the last of `out`
  /// (interp --lerp's fields).
  std::size_t trailing = 0;
  /// Several representations (--to all): JSON writes one member each, text one labelled
  /// line each (a matrix as its rows), CSV the `out` names.
  std::vector<Part> parts = {};
  /// The unit the input's time field says it counts, as a reader resolved its name
  /// (written_time_unit): "s", "ms", "us", "ns", "frames", or empty when the name says none.
  std::string time_unit = {};

  /// Fields read by name, written under `outs`.
  static Layout flat(std::vector<Family> families, std::vector<OutNames> outs);
  /// Output names only (a record that is written, not read: random, a mean).
  static Layout written(std::vector<std::string> out);
  /// One member holding the values ({"quat": [...]}); `leading` members before it.
  static Layout nested_member(std::vector<std::string> members, std::vector<std::string> out,
                              std::string nested_out, std::size_t group, std::size_t leading = 0,
                              std::size_t trailing = 0);

  /// This layout for records that write their first output value, a time, as a field of
  /// their own (its text exact): `out` less its first name, a nested member's leading
  /// members one fewer. interp's samples and delta's motions are written under it.
  Layout time_apart() const;
};

/// A field that is not part of the rotation: kept, value and place, in the output.
struct Field {
  // csv: the raw CSV field (quotes and all); json: the raw JSON value; text: the text
  // itself (a token of a text line), quoted as each format needs it.
  enum class Kind { csv, json, text };
  std::string name;
  std::string text;
  Kind kind = Kind::csv;
};

/// Where output values go inside a JSON object member's text: `count` of them from the
/// group's output value `first`, at `at`, their names there without the object's `path`
/// ("pose.orientation.").
struct Hole {
  std::size_t at = 0;
  std::size_t first = 0;
  std::size_t count = 0;
  std::string path;
};

/// One rotation of a record that holds several (--columns given more than once: the
/// joints of a BVH frame line), or one picked from other fields (--columns 5-8).
struct Group {
  std::size_t first = 0;           // its values: values[first, first + count)
  std::size_t count = 0;
  std::size_t at = 0;              // its output goes before passthrough[at]
  const Layout* layout = nullptr;  // the names of its output (named records); else none
  /// A rotation (or pose) inside a JSON object member ({"pose": {"orientation": {...}}},
  /// --columns pose.orientation.x,...): that member's key, its text with the values'
  /// members cut out and `holes` where the output members go, in the text's order. The layout's output names
  /// are the full paths (pose.orientation.alpha), for flat formats. `rest` is the member
  /// without the values (JSON), written as a field of its own in flat formats; empty when
  /// the member holds nothing else. Empty key: top level.
  std::string object_key;
  std::string object_text;
  std::vector<Hole> holes;
  std::string rest;
};

struct Record {
  std::vector<double> values;         // the command's input values, in its order
  std::vector<std::size_t> columns;   // 1-based column of each value, for messages
  std::size_t line = 0;               // 1-based line of the input; 0 for the command line

  const Layout* layout = nullptr;     // the named layout matched; nullptr: positional
  std::vector<Field> passthrough;     // the other fields, in order
  std::size_t values_at = 0;          // the output values go before passthrough[values_at]
  /// Empty: the values are one rotation, written at values_at under `layout` (the common
  /// case). Otherwise the rotations of --columns, in order; each group's output has the
  /// same number of values (the output values divided evenly).
  std::vector<Group> groups;
  /// With InputSpec::keep_time, the text of the time value as written (interp's exact
  /// times: 1403636579758555392 is no double).
  std::string time;

  /// Inline for the hot path; what most records do not hold is cleared out of line.
  [[gnu::always_inline]] void clear() {
    values.clear();
    columns.clear();
    layout = nullptr;
    values_at = 0;
    if (!passthrough.empty() || !groups.empty() || !time.empty()) clear_rest();
  }

 private:
  [[gnu::noinline]] void clear_rest() {
    passthrough.clear();
    groups.clear();
    time.clear();
  }
};

/// Visits the parts of an output record in order: field(f) for each pass-through field,
/// values(layout, first, count, group) for each group of output values (one group of all
/// of them, group nullptr, unless the record has groups). `out` is the number of output
/// values.
template <class F, class V>
void for_each_part(const Record& in, std::size_t out, F field, V values) {
  const std::size_t groups = in.groups.empty() ? 1 : in.groups.size();
  const std::size_t each = out / groups;
  std::size_t g = 0;
  for (std::size_t i = 0; i <= in.passthrough.size(); ++i) {
    if (in.groups.empty()) {
      if (i == in.values_at) values(in.layout, std::size_t{0}, out, static_cast<const Group*>(nullptr));
    } else {
      for (; g < in.groups.size() && in.groups[g].at == i; ++g) {
        values(in.groups[g].layout, g * each, each, &in.groups[g]);
      }
    }
    if (i == in.passthrough.size()) break;
    field(in.passthrough[i]);
  }
}

}  // namespace orient::io
