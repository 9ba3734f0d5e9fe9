#include "cli/driver.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>

#include "cli/errors.hpp"
#include "cli/files.hpp"
#include "core/errors.hpp"
#include "core/quaternion.hpp"
#include "io/blocks.hpp"
#include "io/fields.hpp"
#include "io/format.hpp"
#include "io/number.hpp"
#include "io/text.hpp"

namespace orient::cli {

namespace {

/// What a run says on standard error: warnings (the first few named, the rest counted,
/// never a flood) and the records skipped under --keep-going. A worker's (--threads) are
/// held with its block and said, in input order, by the thread that writes the output.
class Diagnostics {
 public:
  explicit Diagnostics(io::Block* held = nullptr) : held_(held) {}
  ~Diagnostics() {
    if (held_ == nullptr && count_ > kNamed) {
      std::fprintf(stderr, "orient: warning: %zu more warnings not shown\n", count_ - kNamed);
    }
  }
  Diagnostics(const Diagnostics&) = delete;
  Diagnostics& operator=(const Diagnostics&) = delete;

  void warn(const io::Position& where, const std::string& what) {
    if (++count_ > kNamed) {
      if (held_ != nullptr) ++held_->unsaid_warnings;
      return;
    }
    say(true, "orient: warning: " + where.text() + ": " + what + "\n");
  }
  void skipped(const io::InputError& e) { say(false, "orient: " + e.where().text() + ": " + e.what() + "\n"); }
  /// What a block's worker held, said here in order.
  void repeat(const io::Block& b) {
    for (const io::Said& s : b.said) {
      if (!s.warning || ++count_ <= kNamed) std::fputs(s.line.c_str(), stderr);
    }
    count_ += b.unsaid_warnings;
  }

 private:
  void say(bool warning, std::string line) {
    if (held_ != nullptr) {
      held_->said.push_back({warning, std::move(line)});
    } else {
      std::fputs(line.c_str(), stderr);
    }
  }
  static constexpr std::size_t kNamed = 5;
  std::size_t count_ = 0;
  io::Block* held_;
};

// A measure in a warning: six significant digits (a norm of 1e+200 or 1e-200 included).
std::string measure(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Turns what the core noticed into warnings, or under --strict into errors.
void report(const Notes& notes, const io::Position& where, bool strict, Diagnostics& diag) {
  // Under --strict the record is refused, so the message says what it is, not what was
  // done to it.
  if (notes.renormalised()) {
    if (strict) {
      throw io::InputError(where, "not a unit quaternion: its norm is " +
                                      (std::isfinite(notes.quat_norm) ? measure(notes.quat_norm) : "beyond the range of a double") +
                                      " (--strict)");
    }
    diag.warn(where, "quaternion normalised: its norm was " +
                         (std::isfinite(notes.quat_norm) ? measure(notes.quat_norm) : "beyond the range of a double"));
  }
  if (notes.projected()) {
    if (strict) {
      throw io::InputError(where, "not a rotation matrix: max |M^T M - I| is " + measure(notes.orthogonality_error) +
                                      " (--strict)");
    }
    diag.warn(where, "matrix replaced by the nearest rotation: max |M^T M - I| was " +
                         measure(notes.orthogonality_error));
  }
  if (notes.gimbal_lock) {
    diag.warn(where, "gimbal lock: only the sum or difference of the first and third angles "
                     "is defined; the third angle was set to 0");
  }
  if (notes.caveat != nullptr) diag.warn(where, notes.caveat);
}

// The position of a record as a whole: its first value (SPEC.md: every message names
// SOURCE:LINE:COLUMN); on the command line, just "command line".
io::Position record_position(const std::string& source, const io::Record& rec) {
  return {source, rec.line, rec.line == 0 || rec.columns.empty() ? 0 : rec.columns.front()};
}

// Writes output records; the first output of an input record first reports what the core
// noticed about it (so that --strict rejects a record before any of it is written).
class RecordSink final : public Sink {
 public:
  RecordSink(io::Writer& writer, const std::string& source, bool strict, Diagnostics& diag,
             std::optional<io::Cleaner> cleaner)
      : writer_(writer), source_(source), strict_(strict), diag_(diag), cleaner_(std::move(cleaner)) {}
  virtual ~RecordSink() = default;
  RecordSink(const RecordSink&) = delete;
  RecordSink& operator=(const RecordSink&) = delete;

  /// The input record whose outputs follow, and what the core noticed about it.
  void start(const io::Record* rec, const Notes* notes) {
    rec_ = rec;
    notes_ = notes;
  }
  void emit(const io::Record& shape, std::span<const double> values) override {
    report_pending();
    // No NaN reaches a writer: decode() returns a finite unit quaternion or throws, and
    // every encoding of a unit quaternion is finite (the property tester and the fuzz
    // targets check every representation). A check here cost 1% of the CSV path.
    if (cleaner_ && cleaner_->changes(values)) {  // the default output: values near a short decimal written as it
      cleaned_.resize(values.size());
      cleaner_->apply(values, cleaned_);
      values = cleaned_;
    }
    writer_.write(shape, values);  // (io::RecordRejected is positioned by the caller)
    ++written_;
  }
  std::size_t written() const { return written_; }
  void report_pending() {
    if (notes_ == nullptr) return;
    const Notes& n = *notes_;
    notes_ = nullptr;
    if (n.renormalised() || n.projected() || n.gimbal_lock || n.caveat != nullptr) say(n);
  }

 private:
  [[gnu::noinline]] void say(const Notes& n) { report(n, record_position(source_, *rec_), strict_, diag_); }
  io::Writer& writer_;
  const std::string& source_;
  bool strict_;
  Diagnostics& diag_;
  const io::Record* rec_ = nullptr;
  const Notes* notes_ = nullptr;
  std::optional<io::Cleaner> cleaner_;
  std::vector<double> cleaned_;
  std::size_t written_ = 0;
};

// Runs one record through the flow, turning core errors into input errors at the
// offending value's column. (The position is built only when there is something to say:
// this is the hot path.)
// "expected 4 values (w x y z), found 8 values", and for a positional record that holds
// more than one rotation takes, the --columns that would pick one (TUM: the last four).
std::string count_message(const Flow& flow, const io::Record& rec, std::size_t found) {
  std::string what = "expected " + flow.expects + ", found " + std::to_string(found) + " values";
  if (flow.pose_takes && flow.pose_takes(found)) {  // (KITTI's 12, TUM's 7: a pose)
    return what + "; " + std::to_string(found) + " values are a pose (a rotation and a translation): give --pose";
  }
  if (rec.layout != nullptr || !rec.groups.empty() || rec.line == 0) return what;
  for (std::size_t take = found - 1; take > 0; --take) {
    if (!flow.accepts(take, false)) continue;
    what += "; to convert " + std::to_string(take) + " of them, give --columns " +
            std::to_string(found - take + 1) + "-" + std::to_string(found) + " (the last " +
            std::to_string(take) + ") or other positions";
    if (flow.groups && found % take == 0) {
      what += ", or --columns once per rotation (--columns 1-" + std::to_string(take) +
              " --columns " + std::to_string(take + 1) + "-" + std::to_string(2 * take) + " ...)";
    }
    break;
  }
  return what;
}

// `accepted`: a value count of a stream record already accepted (a stream's records are
// mostly of one count, and asking the flow is two std::function calls on the hot path).
// (Inline in the record loop: this is the hot path.)
[[gnu::always_inline]] inline void flow_record(const Flow& flow, const Flow::Record& record, const io::Record& rec,
                                               const std::string& source, RecordSink& sink, std::size_t& accepted) {
  if (rec.groups.empty() && rec.values.size() != accepted) {
    if (!flow.accepts(rec.values.size(), rec.line == 0)) {
      throw io::InputError(record_position(source, rec), count_message(flow, rec, rec.values.size()));
    }
    if (rec.line != 0) accepted = rec.values.size();
  }
  for (const io::Group& g : rec.groups) {
    if (!flow.accepts(g.count, false)) {
      throw io::InputError({source, rec.line, g.count == 0 ? 0 : rec.columns[g.first]},
                           count_message(flow, rec, g.count) + " in a --columns group");
    }
  }
  Notes notes;
  sink.start(&rec, &notes);
  try {
    record(rec, sink, notes);
  } catch (const InvalidValue& e) {
    sink.start(nullptr, nullptr);
    const int at = e.value_index();  // (of the whole record: a group's mapping adds its first)
    io::Position where = record_position(source, rec);
    if (at >= 0 && static_cast<std::size_t>(at) < rec.columns.size()) {
      where.column = rec.columns[static_cast<std::size_t>(at)];
    }
    throw io::InputError(where, e.what());
  } catch (const io::RecordRejected& e) {  // the writer cannot write it: nothing was
    sink.start(nullptr, nullptr);
    throw io::InputError(record_position(source, rec), e.what());
  }
  sink.report_pending();
}

// A positional record's value at flow.lead moved to the front (a time, a weight).
void lead(const Flow& flow, io::Record& rec, const std::string& source) {
  if (flow.lead > rec.values.size()) {
    throw io::InputError(record_position(source, rec), flow.lead_flag + ": the record has " +
                                                           std::to_string(rec.values.size()) + " values");
  }
  const auto at = static_cast<std::ptrdiff_t>(flow.lead);
  std::rotate(rec.values.begin(), rec.values.begin() + at - 1, rec.values.begin() + at);
  std::rotate(rec.columns.begin(), rec.columns.begin() + at - 1, rec.columns.begin() + at);
}

}  // namespace


namespace {

int run_command_line(const CommonOptions& opts, const std::vector<std::string>& args,
                     const Flow& flow, Diagnostics& diag) {
  const io::Record rec = command_line_record(args, opts.radians ? AngleUnit::radians : AngleUnit::degrees);
  if (!flow.accepts(rec.values.size(), true)) {
    throw UsageError(count_message(flow, rec, rec.values.size()) + decimal_comma_hint(args));
  }
  Fd out_fd(STDOUT_FILENO);
  if (!opts.output.empty()) out_fd.open(opts.output, O_WRONLY | O_CREAT | O_TRUNC, "writing");
  io::Output output(out_fd.get(), opts.unbuffered || ::isatty(out_fd.get()) != 0);
  const std::unique_ptr<io::Writer> writer = opts.writer(output, io::Format::text);
  const std::string source = "command line";
  RecordSink sink(*writer, source, opts.strict, diag, opts.cleaner(flow.scales));
  if (opts.explain) {  // the worked steps, then the output as always
    try {
      output.buffer() += flow.explain(rec.values);
    } catch (const InvalidValue& e) {
      throw io::InputError(record_position(source, rec), e.what());
    }
  }
  std::size_t accepted = std::numeric_limits<std::size_t>::max();  // (checked above)
  flow_record(flow, flow.record, rec, source, sink, accepted);
  sink.start(nullptr, nullptr);
  try {
    if (flow.end) flow.end(sink);
  } catch (const InvalidValue& e) {
    throw io::InputError(record_position(source, rec), e.what());
  } catch (const io::RecordRejected& e) {
    throw io::InputError(record_position(source, rec), e.what());
  }
  writer->finish();
  output.flush();
  return kSuccess;
}

}  // namespace

namespace {

// The loop every stream's records go through, on one thread or for each block of
// --threads: records from a reader through the flow into a sink.
struct Pump {
  const Flow& flow;
  const Flow::Record& record;
  RecordSink& sink;
  const std::string& source;
  std::size_t accepted = std::numeric_limits<std::size_t>::max();  // no count accepted yet
  std::size_t last_line = 0, last_column = 0;  // of the last record read, for errors at the end

  /// Reads records until the end (true) or until `enough`, asked after each (false). A bad
  /// record goes to `bad`, which throws to stop.
  template <class Bad, class Enough>
  bool run(io::Reader& reader, io::Record& rec, Bad bad, Enough enough) {
    for (;;) {
      try {
        if (!reader.next(rec)) return true;
        last_line = rec.line;  // (numbers only: this is the hot path)
        last_column = rec.columns.empty() ? 0 : rec.columns.front();
        if (flow.lead > 1 && rec.layout == nullptr && rec.groups.empty()) lead(flow, rec, source);
        flow_record(flow, record, rec, source, sink, accepted);
      } catch (const io::InputError& e) {
        bad(e);
      }
      if (enough()) return false;
    }
  }
};

// The threads a stream runs on: --threads, or one, with a note saying why, when the flow
// keeps state across records or the input cannot be cut into blocks.
unsigned stream_threads(const CommonOptions& opts, const Flow& flow, io::Format in) {
  const unsigned threads = io::thread_count(opts.threads);
  if (threads <= 1) return 1;
#if defined(__EMSCRIPTEN__)
  const std::string why = "the web page's orient has no threads";
#else
  const std::string why = !flow.per_thread ? flow.one_thread
                          : opts.unbuffered ? "--unbuffered writes each record as soon as it is read"
                          : in == io::Format::json ? "a JSON document is read element by element, in order"
                                                   : "";
#endif
  if (why.empty()) return threads;
  std::fprintf(stderr, "orient: note: --threads: one thread, as %s\n", why.c_str());
  return 1;
}

// The input's layouts, names and groups: the command's, --to-columns, --columns.
io::InputSpec input_spec(const CommonOptions& opts, const Flow& flow) {
  io::InputSpec spec;
  spec.layouts = flow.layouts;
  spec.hints = flow.hints;
  if (!opts.to_columns.empty()) {  // --to-columns: the output's names, whatever the command's
    std::string error;
    const std::optional<io::ColumnGroup> names = io::parse_column_group(opts.to_columns, error);
    if (!names || names->names.empty()) {
      throw UsageError("--to-columns " + opts.to_columns + ": give the output's field names");
    }
    if (const std::string* twice = io::detail::repeated_name(names->names)) {
      throw UsageError("--to-columns " + opts.to_columns + ": " + *twice + " is given twice");
    }
    for (io::Layout& l : spec.layouts) {
      if (l.out.size() != names->names.size()) {
        throw UsageError("--to-columns names " + std::to_string(names->names.size()) +
                         " fields, but the output has " + std::to_string(l.out.size()) + " values");
      }
      l.out = names->names;
      l.outs = {io::OutNames{{names->names}, -1}};
      l.flat_out = true;
    }
  }
  spec.unit = opts.radians ? AngleUnit::radians : AngleUnit::degrees;
  spec.keep_time = flow.keep_time;
  spec.positional_time = flow.lead > 0 ? flow.lead - 1 : 0;
  spec.groups = column_groups(opts.columns);  // --columns: these fields, whatever the names
  spec.accepts = [&flow](std::size_t n) { return flow.accepts(n, false); };
  if (spec.groups.size() > 1 && !flow.groups) {
    throw UsageError("--columns is given " + std::to_string(spec.groups.size()) +
                     " times, but this command takes one group of fields a record");
  }
  try {
    io::resolve_columns(spec);  // names of a family read by name, in the command's order
  } catch (const io::NameError& e) {
    throw UsageError(e.what());
  }
  return spec;
}

// The input's format (--format, --delimiter, --header, else detected), and in `spec` its
// CSV delimiter and --header line.
io::Format input_format(const CommonOptions& opts, io::LineInput& input, io::InputSpec& spec) {
  // --delimiter: -1 not given, 0 space (the text format), else the CSV delimiter.
  const int forced = opts.delimiter.empty() ? -1 : io::parse_delimiter(opts.delimiter).value_or(',');
  io::Format in_format =
      opts.format.empty() ? io::detect_format(input) : *io::parse_format(opts.format);
  if (forced >= 0 && opts.format.empty()) in_format = forced == 0 ? io::Format::text : io::Format::csv;
  if (!opts.header.empty()) {  // --header: a CSV chunk, whatever its first line looks like
    if (forced == 0 || (!opts.format.empty() && in_format != io::Format::csv)) {
      throw UsageError(std::string("--header: only a CSV input has a header line; the input is ")
                           .append(forced == 0 ? "text (--delimiter space)" : opts.format));
    }
    in_format = io::Format::csv;
    spec.header = opts.header;
  }
  spec.delimiter = forced > 0                         ? static_cast<char>(forced)
                   : !opts.header.empty()             ? io::delimiter_of(opts.header)
                   : in_format == io::Format::csv     ? io::detect_delimiter(input)
                                                      : ',';
  return in_format;
}

// What a stream's run holds, for the part of it on threads.
struct Stream {
  const CommonOptions& opts;
  const Flow& flow;
  const std::string& source;
  io::ByteSource& bytes;
  io::LineInput& input;
  io::Reader& reader;
  io::Writer& writer;
  io::Output& output;
  const std::optional<io::Cleaner>& cleaner;
  Diagnostics& diag;
  Pump& pump;
  io::Record& rec;
  const std::function<void(const io::InputError&)>& fail;
  int& status;
};

// The rest of a stream in blocks on `threads` (io/blocks), each read by a fork of the
// reader and written by a fork of the writer, delivered here in input order.
void run_in_blocks(const Stream& st, unsigned threads) {
  const CommonOptions& opts = st.opts;
  const Flow& flow = st.flow;
  const std::string& source = st.source;
  io::ByteSource& bytes = st.bytes;
  io::LineInput& input = st.input;
  io::Reader* const reader = &st.reader;
  io::Writer* const writer = &st.writer;
  io::Output& output = st.output;
  const std::optional<io::Cleaner>& cleaner = st.cleaner;
  Diagnostics& diag = st.diag;
  Pump& pump = st.pump;
  io::Record& rec = st.rec;
  const auto& fail = st.fail;
  int& status = st.status;
  io::BlockPlan plan;
  plan.threads = threads;
  plan.block_bytes = opts.block_size;
  plan.record_end = [&](std::string_view b) { return reader->record_end(b); };
  plan.worker = [&]() -> std::function<void(io::Block&)> {
    return [&, record = flow.per_thread()](io::Block& b) {
      io::Output out(io::Output::kMemory, false);
      out.buffer().reserve(2 * b.bytes.size());  // (about what a block's records become)
      io::StringSource block_bytes(std::move(b.bytes));
      io::LineInput lines(block_bytes, source, b.first_line);
      const std::unique_ptr<io::Reader> r = reader->fork(lines);
      const std::unique_ptr<io::Writer> w = writer->fork(out);
      Diagnostics said(&b);
      RecordSink s(*w, source, opts.strict, said, cleaner);
      Pump p{flow, record, s, source};
      io::Record one;
      try {
        p.run(*r, one, [&](const io::InputError& e) {
          if (!opts.keep_going) throw e;
          said.skipped(e);
          b.status = kInvalidInput;
        }, [] { return false; });
      } catch (...) {  // (delivered in order, after the output before it)
        b.stopped = std::current_exception();
      }
      b.out = std::move(out.buffer());
      b.last_line = p.last_line;
      b.last_column = p.last_column;
    };
  };
  plan.deliver = [&](io::Block& b) {
    output.append(b.out);
    diag.repeat(b);
    if (b.status != kSuccess) status = b.status;
    if (b.last_line != 0) {
      pump.last_line = b.last_line;
      pump.last_column = b.last_column;
    }
    if (b.stopped) {
      try {
        std::rethrow_exception(b.stopped);
      } catch (const io::InputError& e) {
        fail(e);  // (throws)
      }
    }
    return true;
  };
  io::BlockRest rest = io::run_blocks(bytes, input.take_buffered(), input.next_line_number(), plan);
  if (!rest.cut) {  // a record no block holds: the rest on this thread
    io::StringSource tail(std::move(rest.bytes), &bytes);
    io::LineInput lines(tail, source, rest.first_line);
    pump.run(*reader->fork(lines), rec, fail, [] { return false; });
  }
}

// A flow that maps (Flow::map) with its record functions: each --columns group on its own,
// --continuous per group, the positional layout; one per thread unless continuous.
Flow mapped(const Flow& mapping) {
  Flow flow = mapping;
  flow.groups = true;
  if (mapping.continuity) {  // continuous angles leave their ranges: -180 stays -180
    for (Scale& s : flow.scales) s.half_open = false;
  }
  // A record function with its own output buffers (one per thread under --threads).
  auto make = [&mapping]() -> Flow::Record {
    struct State {
      std::vector<double> out;
      io::Record shaped;                   // a positional record given the positional layout
      std::vector<Continuity> continuity;  // one for each group of a record
    };
    // The uncommon records out of line, so that the common one's call is lean (the hot path).
    auto rest = [](const Flow& m, State& s, const io::Record& in, Sink& sink,
                   Notes& notes) __attribute__((noinline)) {
      std::vector<double>& out = s.out;
      auto continuous = [&](std::size_t group, std::size_t from) {
        while (s.continuity.size() <= group) s.continuity.push_back(*m.continuity);
        s.continuity[group].apply(std::span<double>(out).subspan(from));
      };
      if (in.groups.empty()) {
        m.map(in.values, out, notes);
        if (m.continuity) continuous(0, 0);
      } else {  // --columns: each rotation of the record on its own, its output in its place
        const std::span<const double> all(in.values);
        for (std::size_t k = 0; k < in.groups.size(); ++k) {
          const io::Group& g = in.groups[k];
          const std::size_t from = out.size();
          try {
            m.map(all.subspan(g.first, g.count), out, notes);
          } catch (const InvalidValue& e) {
            rethrow_at(e, static_cast<int>(g.first));
          }
          if (m.continuity) continuous(k, from);
        }
      }
      if (m.positional && in.layout == nullptr && in.groups.empty()) {
        s.shaped = in;
        s.shaped.layout = &*m.positional;
        sink.emit(s.shaped, out);
        return;
      }
      sink.emit(in, out);
    };
    return [&mapping, rest, s = std::make_shared<State>()](const io::Record& in, Sink& sink, Notes& notes) {
      s->out.clear();
      if (!in.groups.empty() || mapping.continuity || mapping.positional) {
        rest(mapping, *s, in, sink, notes);
        return;
      }
      mapping.map(in.values, s->out, notes);  // one rotation: the common record
      sink.emit(in, s->out);
    };
  };
  flow.record = make();
  if (!mapping.continuity) flow.per_thread = make;
  flow.one_thread = "--continuous keeps each record's values near the record's before it";
  return flow;
}


}  // namespace

int run_flow(const CommonOptions& opts, const std::vector<std::string>& args, const Flow& flow) {
  if (flow.map && !flow.record) return run_flow(opts, args, mapped(flow));  // (flow outlives the call)
  Diagnostics diag;
  if (opts.explain && !flow.explain) throw UsageError("explain does not take this command (orient explain --help)");
  if (opts.explain && args.empty()) throw UsageError("explain shows the steps for values given on the command line");
  if (!args.empty()) {
    if (const char* stream = opts.stream_option()) {  // (values given: no input is read)
      throw UsageError(std::string(stream).append(" is for records read from a stream, but the values are given on "
                                                  "the command line: give one or the other"));
    }
    return run_command_line(opts, args, flow, diag);
  }

  Fd in_fd(STDIN_FILENO);
  std::string source = "stdin";
  if (!opts.input.empty()) {
    in_fd.open(opts.input, O_RDONLY, "reading");
    source = opts.input;
  }
  refuse_output_is_input(in_fd.get(), source, opts.output);  // before anything is truncated
  Fd out_fd(STDOUT_FILENO);
  if (!opts.output.empty()) out_fd.open(opts.output, O_WRONLY | O_CREAT | O_TRUNC, "writing");
  io::Output output(out_fd.get(), opts.unbuffered || ::isatty(out_fd.get()) != 0);

  io::FdSource bytes(in_fd.get(), source);
  io::LineInput input(bytes, source);

  io::InputSpec spec = input_spec(opts, flow);
  const io::Format in_format = input_format(opts, input, spec);
  const char out_delimiter = in_format == io::Format::csv ? spec.delimiter : ',';
  std::unique_ptr<io::Reader> reader;
  try {
    reader = io::make_reader(in_format, input, spec);
  } catch (const io::NameError& e) {  // --header's names
    throw UsageError(e.what());
  }
  const std::unique_ptr<io::Writer> writer = opts.writer(output, in_format, out_delimiter);
  const std::optional<io::Cleaner> cleaner = opts.cleaner(flow.scales);
  RecordSink sink(*writer, source, opts.strict, diag, cleaner);

  int status = kSuccess;
  Pump pump{flow, flow.record, sink, source};
  auto last = [&] { return io::Position{source, pump.last_line, pump.last_column}; };
  bool ended = false;
  auto end = [&] {  // the end of the input: a flow may still have output (interp)
    if (ended || !flow.end) return;
    ended = true;
    sink.start(nullptr, nullptr);
    try {
      flow.end(sink);
    } catch (const InvalidValue& e) {
      throw io::InputError(last(), e.what());
    } catch (const io::RecordRejected& e) {
      throw io::InputError(last(), e.what());
    }
  };
  auto fail = [&](const io::InputError& e) {
    if (!opts.keep_going) {
      try {
        if (!flow.aggregate) end();  // what the records before the bad one determine...
      } catch (const io::InputError&) {  // (the first error is the one reported)
      }
      try {
        writer->finish();  // ... well formed
        output.flush();
      } catch (const io::BrokenPipe&) {  // nobody reads the output: the input error stands
      } catch (const io::IoError&) {
        // A full disk as well: both are reported, the input error first, and the status
        // is that of the I/O failure (the output is incomplete).
        std::fprintf(stderr, "orient: %s: %s\n", e.where().text().c_str(), e.what());
        throw;
      }
      throw e;
    }
    diag.skipped(e);
    status = kInvalidInput;
  };

  io::Record rec;
  const unsigned threads = stream_threads(opts, flow, in_format);
  if (threads <= 1) {
    pump.run(*reader, rec, fail, [] { return false; });
  } else if (!pump.run(*reader, rec, fail, [&] { return sink.written() > 0 && reader->fork(input) != nullptr; })) {
    // One thread until the first record is written (the header read, the output's shape
    // set), then the rest in blocks on `threads`, written here in order.
    run_in_blocks(Stream{opts, flow, source, bytes, input, *reader, *writer, output, cleaner, diag, pump, rec, fail,
                         status},
                  threads);
  }
  try {
    end();
  } catch (const io::InputError& e) {
    fail(e);
  }
  writer->finish();
  output.flush();
  return status;
}

}  // namespace orient::cli
