#include "cli/driver.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/errors.hpp"
#include "core/errors.hpp"
#include "io/number.hpp"
#include "io/text.hpp"

namespace orient::cli {

namespace {

/// Warnings: the first few are named, the rest counted, never a flood.
class Diagnostics {
 public:
  void warn(const io::Position& where, const std::string& what) {
    constexpr int kNamed = 5;
    if (++count_ <= kNamed) {
      std::fprintf(stderr, "orient: warning: %s: %s\n", where.text().c_str(), what.c_str());
    }
  }
  ~Diagnostics() {
    constexpr int kNamed = 5;
    if (count_ > kNamed) {
      std::fprintf(stderr, "orient: warning: %d more warnings not shown\n", count_ - kNamed);
    }
  }

 private:
  int count_ = 0;
};

std::string fixed6(double v) {
  std::string s;
  io::append_number(s, v, 6);
  return s;
}

// Turns what the core noticed into warnings, or under --strict into errors.
void report(const Notes& notes, const io::Position& where, bool strict, Diagnostics& diag) {
  auto issue = [&](const std::string& what) {
    if (strict) throw io::InputError(where, what + " (--strict)");
    diag.warn(where, what);
  };
  if (notes.renormalised()) issue("quaternion normalised: its norm was " + fixed6(notes.quat_norm));
  if (notes.projected()) {
    issue("matrix replaced by the nearest rotation: max |M^T M - I| was " +
          fixed6(notes.orthogonality_error));
  }
  if (notes.gimbal_lock) {
    diag.warn(where, "gimbal lock: only the sum or difference of the first and third angles "
                     "is defined; the third angle was set to 0");
  }
}

// Maps one record, turning core errors into input errors at the offending value's column.
void map_record(const Mapping& mapping, const io::Record& rec, io::Position where,
                std::vector<double>& out, bool strict, Diagnostics& diag) {
  if (!mapping.accepts(rec.values.size())) {
    throw io::InputError(where, "expected " + mapping.expects + ", found " +
                                    std::to_string(rec.values.size()) + " values");
  }
  Notes notes;
  out.clear();
  try {
    mapping.map(rec.values, out, notes);
  } catch (const InvalidValue& e) {
    const int at = e.value_index();
    if (at >= 0 && static_cast<std::size_t>(at) < rec.columns.size()) {
      where.column = rec.columns[static_cast<std::size_t>(at)];
    }
    throw io::InputError(where, e.what());
  }
  report(notes, where, strict, diag);
}

bool looks_like_option(const std::string& arg) {
  return arg.size() >= 2 && arg[0] == '-' && !io::parse_number(arg) &&
         (std::isalpha(static_cast<unsigned char>(arg[1])) != 0 || arg[1] == '-');
}

}  // namespace

std::vector<double> parse_values(const std::string& flag, const std::string& text) {
  io::Record rec;
  std::size_t value_number = 0;
  std::string spaced = text;
  for (char& c : spaced) {
    if (c == ' ' || c == '\t') c = ',';
  }
  try {
    io::append_argument(rec, spaced, value_number);
  } catch (const io::InputError& e) {
    throw UsageError(flag + ": " + e.what());
  }
  return rec.values;
}

int run_mapping(const CommonOptions& opts, const std::vector<std::string>& args,
                const Mapping& mapping) {
  Diagnostics diag;
  std::vector<double> out;

  std::FILE* out_file = stdout;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> owned(nullptr, &std::fclose);
  if (!opts.output.empty()) {
    owned.reset(std::fopen(opts.output.c_str(), "w"));
    if (!owned) throw io::IoError("cannot open " + opts.output + " for writing");
    out_file = owned.get();
  }
  io::Writer writer(out_file, opts.precision);

  if (!args.empty()) {  // values on the command line: one record, written as text
    io::Record rec;
    std::size_t value_number = 0;
    for (const std::string& arg : args) {
      if (looks_like_option(arg)) throw UsageError("unknown option " + arg);
      io::append_argument(rec, arg, value_number);
    }
    if (!mapping.accepts(rec.values.size())) {
      throw UsageError("expected " + mapping.expects + ", found " +
                       std::to_string(rec.values.size()) + " values");
    }
    map_record(mapping, rec, {"command line", 0, 0}, out, opts.strict, diag);
    writer.write(out);
    writer.flush();
    return kSuccess;
  }

  std::ifstream file;
  std::istream* in = &std::cin;
  std::string source = "stdin";
  if (!opts.input.empty()) {
    file.open(opts.input);
    if (!file) throw io::IoError("cannot open " + opts.input + " for reading");
    in = &file;
    source = opts.input;
  }
  io::TextReader reader(*in, source);
  io::Record rec;
  int status = kSuccess;
  for (;;) {
    try {
      if (!reader.next(rec)) break;
      map_record(mapping, rec, {source, rec.line, 0}, out, opts.strict, diag);
      writer.write(out);
    } catch (const io::InputError& e) {
      if (!opts.keep_going) {
        writer.flush();  // every record before the bad one is written first
        throw;
      }
      std::fprintf(stderr, "orient: %s: %s\n", e.where().text().c_str(), e.what());
      status = kInvalidInput;
    }
  }
  writer.flush();
  return status;
}

}  // namespace orient::cli
