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

/// How a command's values are named in a record with named fields (a CSV header, a JSON
/// object). `in` lists the input fields in the order the command takes their values; a
/// nested layout instead has one member holding them all as an array ({"quat": [...]}).
/// `out` names the output values the same way (CSV headers, flat JSON members); a nested
/// layout writes them as one member `nested_out`, in inner arrays of `group` values
/// (matrix rows) when group is not 0.
/// One of several representations written together (--to all): its member name in JSON,
/// its number of values (rows of a matrix), and its label in text.
struct Part {
  std::string name;
  std::size_t count = 0;
  std::size_t rows = 0;
  std::string label;
};

struct Layout {
  std::vector<std::string> in;
  std::vector<std::string> out;
  bool nested = false;
  std::string nested_out;
  std::size_t group = 0;
  /// Other names of each `in` field in headers as tools write them (qw for w, roll for
  /// the x angle), matched as detail::match_layout says; empty: none.
  std::vector<std::vector<std::string>> aliases = {};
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

/// One rotation of a record that holds several (--columns given more than once: the
/// joints of a BVH frame line), or one picked from other fields (--columns 5-8).
struct Group {
  std::size_t first = 0;           // its values: values[first, first + count)
  std::size_t count = 0;
  std::size_t at = 0;              // its output goes before passthrough[at]
  const Layout* layout = nullptr;  // the names of its output (named records); else none
  /// A rotation inside a JSON object member (--columns pose.orientation.x,...): that
  /// member's key, its text with the rotation's members cut out and `hole` where the
  /// output members go, and the path of the rotation's object ("pose.orientation.") that
  /// prefixes its output names in flat formats. `rest` is the member without the
  /// rotation (JSON), written as a field of its own in flat formats; empty when the member
  /// holds nothing else. Empty key: top level.
  std::string object_key;
  std::string object_text;
  std::size_t hole = 0;
  std::string path;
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

  void clear() {
    values.clear();
    columns.clear();
    layout = nullptr;
    passthrough.clear();
    values_at = 0;
    groups.clear();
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
