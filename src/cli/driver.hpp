// The record flow every command shares: values from the command line or records from a
// stream, mapped one by one, written out; errors and warnings reported with positions.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cli/layouts.hpp"
#include "cli/options.hpp"
#include "cli/values.hpp"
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

}  // namespace orient::cli
