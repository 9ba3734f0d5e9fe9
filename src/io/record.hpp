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
struct Layout {
  std::vector<std::string> in;
  std::vector<std::string> out;
  bool nested = false;
  std::string nested_out;
  std::size_t group = 0;
};

/// A field that is not part of the rotation: kept, value and place, in the output.
struct Field {
  enum class Kind { csv, json };  // csv: the raw CSV field; json: the raw JSON value
  std::string name;
  std::string text;
  Kind kind = Kind::csv;
};

struct Record {
  std::vector<double> values;         // the command's input values, in its order
  std::vector<std::size_t> columns;   // 1-based column of each value, for messages
  std::size_t line = 0;               // 1-based line of the input; 0 for the command line

  const Layout* layout = nullptr;     // the named layout matched; nullptr: positional
  std::vector<Field> passthrough;     // named records: the other fields, in order
  std::size_t values_at = 0;          // the output values go before passthrough[values_at]

  void clear() {
    values.clear();
    columns.clear();
    layout = nullptr;
    passthrough.clear();
    values_at = 0;
  }
};

}  // namespace orient::io
