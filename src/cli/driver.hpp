// The record flow every command shares: values from the command line or records from a
// stream, mapped one by one, written out; errors and warnings reported with positions.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cli/options.hpp"
#include "core/continuity.hpp"
#include "core/representation.hpp"
#include "io/record.hpp"

namespace orient::cli {

/// Where a flow writes its output records.
class Sink {
 public:
  /// Writes one output record: values in the shape of `shape` (layout, pass-through).
  virtual void emit(const io::Record& shape, std::span<const double> values) = 0;

 protected:
  ~Sink() = default;
};

/// What a command does to records. Most map one record's values to output values
/// (`map`: convert, inverse, compose, rotate ...); the others (interp, delta, mean) give
/// `record`, which may emit any number of output records, and `end`, called after the
/// input, which may emit more.
struct Flow {
  using Record = std::function<void(const io::Record& in, Sink& out, Notes& notes)>;
  /// The value counts taken per record, from the command line (true) or a stream.
  std::function<bool(std::size_t count, bool command_line)> accepts;
  std::string expects;
  std::vector<io::Layout> layouts;
  std::vector<io::Hint> hints;
  /// Positional records (without names): the value at this 1-based position is moved to
  /// the front, where the flow takes it (interp's time, mean's weight); 0: none.
  std::size_t lead = 0;
  std::string lead_flag;  // the option that set it, for messages ("--time-column 3")
  /// Whether the reader keeps the text of each record's time, the first value (interp's
  /// exact times: io::Record::time).
  bool keep_time = false;
  /// One in, one out: maps one rotation's values to output values, each --columns group
  /// of a record on its own; throws InvalidValue for a bad value. Called from several
  /// threads at once (--threads): it keeps no state. run_flow makes `record` of it.
  std::function<void(std::span<const double> in, std::vector<double>& out, Notes& notes)> map;
  /// With `map`: how positional records are written, when not as positional (--to all:
  /// labelled), and --continuous's state (a copy per --columns group).
  std::optional<io::Layout> positional;
  std::optional<Continuity> continuity;
  /// Called per input record (line 0: the command line); throws InvalidValue for a bad
  /// value, io::InputError for a bad record.
  Record record;
  /// --threads: makes a record function with state of its own, for one worker thread:
  /// the records of a block are mapped by one, blocks by many at once, so the output of a
  /// record may depend on no record before it (beyond what `record` knew when the threads
  /// started). Empty: the flow runs on one thread, because `one_thread`.
  std::function<Record()> per_thread;
  std::string one_thread = "each record's output depends on the records before it";
  /// Called once after the last record.
  std::function<void(Sink& out)> end;
  /// Whether `end` writes an aggregate of every record (mean, align): after an invalid
  /// record, without --keep-going, it is not called (an aggregate of some records would
  /// be a wrong answer); interp's end instead writes what the records before determine.
  bool aggregate = false;
  /// Whether a record may hold several --columns groups (`map` maps each on its own);
  /// otherwise a record holds one.
  bool groups = false;
  /// The scale of each output value of one rotation (value_scales), for the default
  /// output's cleaning (io::Cleaner); empty: every value written exactly.
  std::vector<Scale> scales;
  /// orient explain: the worked steps for the command line's one record (cli/explain.hpp),
  /// written before its output; empty: the command cannot be explained.
  std::function<std::string(std::span<const double> in)> explain;
  /// Without --pose, whether the command would take a count as a pose (for the message of
  /// a wrong count: "12 values are a pose ... give --pose"); empty: never.
  std::function<bool(std::size_t)> pose_takes;
};

/// Runs `flow` over `args` (the values given on the command line, one record printed as
/// text) or, when there are none, over the records of --input or standard input.
/// Returns the exit status; throws UsageError, io::InputError, io::IoError.
int run_flow(const CommonOptions& opts, const std::vector<std::string>& args, const Flow& flow);

/// An argument that is an option, not a value: "-x", "--bogus" (but not "-0.5", "-inf",
/// "-pi/2").
bool looks_like_option(const std::string& arg);

/// The values given on the command line as one record (columns: value numbers), angles
/// such as pi/4 or 45° in `unit`. Throws UsageError for an option among them,
/// io::InputError for a non-number.
io::Record command_line_record(const std::vector<std::string>& args, AngleUnit unit = AngleUnit::degrees);

/// For a wrong count of command-line values: a hint when an argument such as 0,966 looks
/// like one value written with a decimal comma (never guessed); empty otherwise.
std::string decimal_comma_hint(const std::vector<std::string>& args);

/// A computed vector as it is written: each component cleaned at its own scale (the
/// magnitude of the terms that made it) when `clean`, an exact copy never (Traced). The
/// commands that compute points and translations clean them so, and give them exact
/// scales for the sink: a value of an exact operation (an identity, a quarter turn's
/// permutation, a copy) is written as given.
Vec3 written(const Traced& v, bool clean);

/// Parses values given to an option such as --left or --by ("0.9 0.4 0 0" or "0.9,0.4,0,0").
std::vector<double> parse_values(const std::string& flag, const std::string& text);

/// An axis given to an option (swing-twist's --axis, lookat's --forward-axis): x, y or z
/// with an optional sign, or when `vectors` three numbers ("0 0 1", 0,0,1), made a unit
/// vector. Throws UsageError naming `flag` for anything else or a vector of no direction.
Vec3 parse_axis(const std::string& flag, const std::string& text, bool vectors);

/// The rows a matrix written as `rep` under `conv` is nested in JSON as: 3 or 4 (4x3 for
/// a pose's row vectors); 0 for other representations.
std::size_t nested_rows(Rep rep, const Convention& conv);

/// The parts of Rep::all written under `conv`: each representation's name, values, label.
std::vector<io::Part> all_parts(const Convention& conv);

/// The families of one rotation (or pose) of `rep` under `conv` listed as `count` values:
/// a pose's position (tx ty tz, and x y z, px py pz, pos_x... as tools name it), then the
/// rotation's names and the families tools give them; a matrix pose's entries are one.
/// `suffix` follows every name (compose's factors: w1 x1 y1 z1).
std::vector<io::Family> rotation_families(Rep rep, const Convention& conv, std::size_t count,
                                          const std::string& suffix = "");

/// The output names of one rotation (or pose) of `to` under `out_conv`: the position's
/// keep the prefix and spelling of the input's family `position_source`, the rotation's
/// those of `rotation_source` (-1: none, orient's own names).
std::vector<io::OutNames> rotation_outs(Rep to, const Convention& out_conv, int position_source,
                                        int rotation_source);

/// The layouts of a record holding one rotation of `from` under `conv` (flat names, and
/// nested {"<from>": [...]}) whose output is one rotation of `to` under `out_conv`.
std::vector<io::Layout> rotation_layouts(Rep from, Rep to, const Convention& conv,
                                         const Convention& out_conv);

/// Throws UsageError when `name`, given to `flag` for another field (a time, a weight),
/// is one of the names of a rotation (or pose) of `rep` under `conv`: it would take a
/// component as the time (interp --time-column w, mean --weights w).
void refuse_rotation_field(const std::string& flag, const std::string& name, Rep rep, const Convention& conv);

/// Names a flag would read as a rotation of `from` (x y z for the angles about x, y, z
/// without --xyz-angles), with the flag: for messages.
std::vector<io::Hint> rotation_hints(Rep from, const Convention& conv);

}  // namespace orient::cli
