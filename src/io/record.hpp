// A record: the numbers of one line of input, and where each came from.
//
// Readers of every format yield records and writers take them, so a command only maps
// values to values. Pass-through fields (a frame number, a label) and field names will
// travel here too when CSV and JSON readers arrive.
#pragma once

#include <cstddef>
#include <vector>

#include "io/errors.hpp"

namespace orient::io {

struct Record {
  std::vector<double> values;
  std::vector<std::size_t> columns;  // 1-based column of each value, for messages
  std::size_t line = 0;              // 1-based line of the input; 0 for the command line

  void clear() {
    values.clear();
    columns.clear();
  }
};

}  // namespace orient::io
