// The options every command shares: conventions, output, error policy. Defined once.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/representation.hpp"
#include "io/format.hpp"
#include "io/number.hpp"

namespace orient::cli {

struct CommonOptions {
  // Conventions (SPEC.md): the same flags on every command, so a pipeline keeps one set.
  // A preset sets a tool's conventions (core/preset.hpp); every flag given overrides it.
  std::string preset, to_preset;  // --preset: both sides; --to-preset: the output's
  std::string order;              // empty: the preset's, else xyz
  bool radians = false;
  bool scalar_last = false, scalar_first = false;
  bool row_vectors = false, column_vectors = false;
  bool column_major = false, row_major = false;
  bool homogeneous = false;
  bool canonical = false;
  bool xyz_angles = false;
  bool pose = false;  // --pose: rotations with translations
  bool continuous = false;  // --continuous: each record's values nearest the previous's
  // The output's own conventions (--to-...), overriding the flags above for the output.
  std::string to_order;  // empty: --order
  bool to_radians = false, to_degrees = false;
  bool to_scalar_last = false, to_scalar_first = false;
  bool to_row_vectors = false, to_column_vectors = false;
  bool to_column_major = false, to_row_major = false;
  std::string to_columns;  // --to-columns: the output field names
  std::string frame, to_frame;  // --frame, --to-frame: coordinate frame codes (FLU, RUF, ...)
  // Output and error policy.
  int precision = -1;
  bool exact = false;  // --exact: every number shortest round trip, none cleaned
  bool strict = false;
  bool keep_going = false;
  bool unbuffered = false;
  std::string input;          // empty: standard input
  std::string output;         // empty: standard output
  std::string format;         // empty: detected
  std::string output_format;  // empty: the input's (text for command-line values)
  std::vector<std::string> columns;  // --columns, once per rotation: its fields (names or positions)
  std::string delimiter;      // --delimiter: csv's field delimiter (empty: detected)

  /// The input's Convention: the --preset's, then the flags. Throws UsageError for a bad
  /// --order, --preset or --frame, or for two flags that contradict each other.
  Convention convention() const;
  /// The output's: convention(), then the --to-preset's (its frame only when the input has
  /// one), then the --to- flags.
  Convention output_convention() const;
  /// How output values at `scales` are cleaned: nullopt under --exact or --precision
  /// (which rounds them itself). Throws UsageError when both are given.
  std::optional<io::Cleaner> cleaner(std::vector<Scale> scales) const;
};

/// Adds the shared options to a command; `opts` must outlive the parse.
void add_common_options(CLI::App& cmd, CommonOptions& opts);

/// The --columns groups. Throws UsageError for a malformed one, or for groups that share
/// a field.
std::vector<io::ColumnGroup> column_groups(const std::vector<std::string>& columns);

/// Adds a --from / --to style option taking a representation name; `written` (an
/// output's) also offers `all`.
CLI::Option* add_rep_option(CLI::App& cmd, const std::string& flag, Rep& rep, const std::string& help,
                            bool written = false);

}  // namespace orient::cli
