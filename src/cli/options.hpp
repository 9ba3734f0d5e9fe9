// The options every command shares: conventions, output, error policy, times. Each is one
// row of the table in options.cpp (name, capability groups, value kind, help line, field,
// check, man page section and entry), from which the parser, --help, the reason a command
// refuses it, the man page's entries and the completions come.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/representation.hpp"
#include "core/times.hpp"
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
  std::string header;         // --header: a headerless CSV input's header line (empty: none)
  bool headerless_output = false;  // --headerless-output: no CSV header row written
  unsigned threads = 1;       // --threads: 0 every core (cli/blocks.hpp)
  std::size_t block_size = 1 << 18;  // --block-size: the bytes of a block of --threads
  bool explain = false;       // orient explain COMMAND: the worked steps, then the output
  // Times (interp, delta).
  std::string time_column;     // --time-column: a name, or a 1-based position (time_column_of)
  std::string time_unit;       // --time-unit: what the time field counts; empty: time_unit_of

  /// The input's Convention: the --preset's, then the flags. Throws UsageError for a bad
  /// --order, --preset or --frame, or for two flags that contradict each other.
  Convention convention() const;
  /// The output's: convention(), then the --to-preset's (its frame only when the input has
  /// one), then the --to- flags.
  Convention output_convention() const;
  /// How output values at `scales` are cleaned: nullopt under --exact or --precision
  /// (which rounds them itself). Throws UsageError when both are given.
  std::optional<io::Cleaner> cleaner(std::vector<Scale> scales) const;
  /// The writer of the records written to `out`: in --output-format, else `fallback`,
  /// with --precision, and `csv_delimiter` for CSV. Throws UsageError for --headerless-output
  /// unless the output is CSV (no other format has a header row to leave out).
  std::unique_ptr<io::Writer> writer(io::Output& out, io::Format fallback, char csv_delimiter = ',') const;
  /// The first option given that says how a stream is read (--input --format --delimiter
  /// --header --columns --threads --block-size), for a usage error when the values are on
  /// the command line instead; nullptr when none is.
  const char* stream_option() const;
  /// Whether output numbers are cleaned (neither --exact nor --precision).
  bool cleans() const { return !exact && precision < 0; }
};

/// The capabilities a command has options for. Each is a group of the shared options; a
/// command declares the groups it takes (add_options), and an option of another group is
/// a usage error that says why (not_taken) and is not in its --help.
enum Capability : unsigned {
  /// How rotations are written, both sides (SPEC: every command that reads or writes
  /// rotations takes them, so one set serves a pipeline): --preset --order --radians
  /// --scalar-last/--scalar-first --row-vectors/--column-vectors --column-major/--row-major
  /// --xyz-angles --frame (the matrix flags as values are read: --4x4 is an output's).
  kConventions = 1U << 0,
  /// The output's own (--to-preset --to-order --to-radians ... --to-row-major), and --4x4
  /// and --canonical, which say how rotations are written only: a command writing rotations.
  kOutputConventions = 1U << 1,
  /// --to-frame: the frame the output is written in (rotations, or rotate's points).
  kOutputFrame = 1U << 2,
  /// --pose: rotations with translations.
  kPose = 1U << 3,
  /// Records read: --input --format --delimiter --header --columns --threads --block-size.
  kRecordsIn = 1U << 4,
  /// Records written: --output --output-format --to-columns --headerless-output --unbuffered
  /// --precision --exact.
  kRecordsOut = 1U << 5,
  /// A stream's errors: --keep-going.
  kErrors = 1U << 6,
  /// --continuous: a written stream kept continuous.
  kContinuity = 1U << 7,
  /// --time-column, --time-unit: the time of each record.
  kTime = 1U << 8,
  /// --output alone, for a command that writes text of its own (check's verdict, identify).
  kTextOut = 1U << 9,
  /// --strict: a command that reads quaternions or matrices, which may need more than rounding.
  kStrict = 1U << 10,
};

/// The groups of a command that maps a stream of rotations to rotations (convert, inverse,
/// compose).
inline constexpr unsigned kRotationStream = kConventions | kOutputConventions | kOutputFrame | kPose |
                                            kRecordsIn | kRecordsOut | kErrors | kStrict | kContinuity;

/// A kind of value options take (their type name in --help: SEQ, PRESET, REP, FORMAT,
/// FRAME, UNIT, METHOD, FILE) and its names, from the table that defines them (nullptr:
/// file names). --help lists them, completions offer them.
struct ValueKind {
  const char* type;
  std::vector<std::string> (*values)();
};
/// The kind named `type`, or nullptr (a number, a list of fields: nothing to offer).
const ValueKind* value_kind(std::string_view type);

/// The man page's entries (roff) of the shared options documented in `section`
/// (conventions, options, records, times), in the table's order.
std::string man_entries(std::string_view section);

/// --time-column's value: its 1-based position (all digits), 0 for a name, nullopt for a
/// position that is 0 or too large.
std::optional<std::size_t> time_column_of(const std::string& text);

/// What a record's time counts: --time-unit when given; else the unit its field's name
/// says (`written`, io::Layout::time_unit: "#timestamp [ns]", t_ms, frame); else, for a
/// `time` (its text) of 18 or more digits and no point, which no clock in seconds reaches
/// (3e10 years), nanoseconds (EuRoC's ground truth names its stamps #timestamp), and
/// `*inferred` is set; else seconds.
TimeUnit time_unit_of(const CommonOptions& o, const std::string& written, std::string_view time = {},
                      bool* inferred = nullptr);

/// The options with --time-column's name put first in --columns' first group (unless it is
/// there already): the reader then takes the time with the rotation's fields, and the time
/// is written back as it was (interp and delta).
CommonOptions time_first_in_columns(const CommonOptions& o);

/// What a record's caveat says when time_unit_of inferred nanoseconds.
inline constexpr const char* kNanosecondsInferred =
    "the time field's name gives no unit and its times have 18 or more digits: read as nanoseconds "
    "(EuRoC, ROS stamps); --time-unit s reads them as seconds";

/// Adds the shared options of `capabilities` to a command; `opts` must outlive the parse.
void add_options(CLI::App& cmd, CommonOptions& opts, unsigned capabilities);

/// Why a command without the capability of orient's option `flag` does not take it ("it
/// reads no records"); empty when `flag` is no shared option of orient's.
std::string not_taken(const std::string& flag);

/// The values given to a command (CLI11's remaining arguments). Throws UsageError
/// "unknown option --x" for an option among them: a command takes only its own.
std::vector<std::string> command_values(CLI::App& cmd);

/// The --columns groups. Throws UsageError for a malformed one, or for groups that share
/// a field.
std::vector<io::ColumnGroup> column_groups(const std::vector<std::string>& columns);

/// "euler quat mat axis rotvec mrp" (and "all" when `written`): the table's names, in order.
std::string rep_list(bool written);

/// Adds a --from / --to style option taking a representation name; `written` (an
/// output's) also offers `all`. The help is `help` with the table's names after its
/// first part ("Representation read (default quat)" -> "Representation read: euler ...
/// (default quat)").
CLI::Option* add_rep_option(CLI::App& cmd, const std::string& flag, Rep& rep, const std::string& help,
                            bool written = false);

}  // namespace orient::cli
