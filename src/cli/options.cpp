#include "cli/options.hpp"

#include <algorithm>
#include <cctype>

#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "core/preset.hpp"
#include "io/format.hpp"

namespace orient::cli {

namespace {

EulerOrder euler_order(const std::string& flag, const std::string& text) {
  const std::optional<EulerOrder> o = parse_euler_order(text);
  if (!o) {
    throw UsageError(flag + " " + text +
                     ": expected one of xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz "
                     "(lower case extrinsic, upper case intrinsic), or transforms3d's sxyz ... rzyz "
                     "(s static, r rotating)");
  }
  return *o;
}

// " blender maya ...": every preset's name, each after a space.
std::string preset_names() {
  std::string names;
  for (const Preset& p : presets()) names.append(" ").append(p.name);
  return names;
}

const Preset& preset_of(const std::string& flag, const std::string& name) {
  if (const Preset* p = find_preset(name)) return *p;
  throw UsageError(flag + " " + name + ": expected one of" + preset_names() + " (orient presets says what each sets)");
}

std::optional<Frame> frame_of(const std::string& flag, const std::string& code) {
  if (code.empty()) return std::nullopt;
  std::optional<Frame> f = parse_frame(code);
  if (!f) {
    throw UsageError(flag + " " + code +
                     ": give where +x, +y, +z point, one letter each of R/L, U/D, F/B (FLU, RUF, "
                     "RDF) or of E/W, N/S, U/D (ENU, NED), three different axes");
  }
  return f;
}

// A pair of flags (--scalar-last / --scalar-first): which one, if either.
std::optional<bool> either(bool yes, bool no, const char* yes_flag, const char* no_flag) {
  if (yes && no) throw UsageError(std::string(yes_flag) + " and " + no_flag + " contradict each other");
  if (yes) return true;
  if (no) return false;
  return std::nullopt;
}

// Angles listed x y z (`why`: the flag or preset that asked) need a Tait-Bryan sequence.
void check_listing(const Convention& c, const std::string& why) {
  if (c.xyz_angles && c.order.proper()) {
    throw UsageError(why + " lists the angles about x, y and z, but " + c.order.name() +
                     " turns twice about one axis: give the angles in sequence order");
  }
}

// Which flag set the listing of `c`, for check_listing.
std::string listing_source(const CommonOptions& o, bool output) {
  if (output && !o.to_preset.empty() && !preset_of("--to-preset", o.to_preset).order.empty()) {
    return "--to-preset " + o.to_preset;
  }
  if (o.xyz_angles || o.preset.empty()) return "--xyz-angles";
  return "--preset " + o.preset;
}

}  // namespace

const char* CommonOptions::stream_option() const {
  if (!input.empty()) return "--input";
  if (!format.empty()) return "--format";
  if (!delimiter.empty()) return "--delimiter";
  if (!header.empty()) return "--header";
  if (!columns.empty()) return "--columns";
  if (threads != 1) return "--threads";
  if (block_size != CommonOptions{}.block_size) return "--block-size";
  return nullptr;
}

std::unique_ptr<io::Writer> CommonOptions::writer(io::Output& out, io::Format fallback, char csv_delimiter) const {
  const io::Format f = output_format.empty() ? fallback : *io::parse_format(output_format);
  if (headerless_output && f != io::Format::csv) {
    throw UsageError(std::string("--headerless-output: only CSV output has a header row; the output is ")
                         .append(io::format_name(f)));
  }
  return io::make_writer(f, out, precision, csv_delimiter, !headerless_output);
}

std::optional<io::Cleaner> CommonOptions::cleaner(std::vector<Scale> scales) const {
  if (exact && precision >= 0) {
    throw UsageError("--exact and --precision contradict each other: --precision " +
                     std::to_string(precision) + " rounds every number to its digits");
  }
  if (exact || precision >= 0) return std::nullopt;
  return io::Cleaner(std::move(scales));
}

Convention CommonOptions::convention() const {
  Convention c;
  if (!preset.empty()) apply_preset(preset_of("--preset", preset), c);
  if (!order.empty()) c.order = euler_order("--order", order);
  c.xyz_angles = c.xyz_angles || xyz_angles;
  c.unit = radians ? AngleUnit::radians : AngleUnit::degrees;
  c.scalar_last = either(scalar_last, scalar_first, "--scalar-last", "--scalar-first").value_or(c.scalar_last);
  c.row_vectors = either(row_vectors, column_vectors, "--row-vectors", "--column-vectors").value_or(c.row_vectors);
  c.column_major = either(column_major, row_major, "--column-major", "--row-major").value_or(c.column_major);
  c.homogeneous = homogeneous;
  c.canonical = canonical;
  c.pose = pose;
  if (!frame.empty()) c.frame = frame_of("--frame", frame);
  check_listing(c, listing_source(*this, false));
  return c;
}

Convention CommonOptions::output_convention() const {
  Convention c = convention();
  const bool input_frame = c.frame.has_value();
  if (!to_preset.empty()) {
    apply_preset(preset_of("--to-preset", to_preset), c);
    if (!input_frame) c.frame.reset();  // no frame to change from: conventions only
  }
  if (!to_frame.empty()) {
    if (!input_frame) {
      throw UsageError("--to-frame " + to_frame + " needs the input's frame: --frame, or a --preset with one");
    }
    c.frame = frame_of("--to-frame", to_frame);
  }
  if (!to_order.empty()) c.order = euler_order("--to-order", to_order);
  if (auto r = either(to_radians, to_degrees, "--to-radians", "--to-degrees")) {
    c.unit = *r ? AngleUnit::radians : AngleUnit::degrees;
  }
  c.scalar_last = either(to_scalar_last, to_scalar_first, "--to-scalar-last", "--to-scalar-first")
                      .value_or(c.scalar_last);
  c.row_vectors = either(to_row_vectors, to_column_vectors, "--to-row-vectors", "--to-column-vectors")
                      .value_or(c.row_vectors);
  c.column_major = either(to_column_major, to_row_major, "--to-column-major", "--to-row-major")
                       .value_or(c.column_major);
  check_listing(c, listing_source(*this, true));
  if (continuous && c.canonical) throw UsageError("--continuous and --canonical contradict each other");
  return c;
}

namespace {

// Each shared option's capability, and why a command without it does not take it.
struct Taken {
  const char* flag;
  Capability capability;
};
constexpr Taken kTaken[] = {
    {"--preset", kConventions}, {"--order", kConventions}, {"--radians", kConventions},
    {"--scalar-last", kConventions}, {"--scalar-first", kConventions}, {"--row-vectors", kConventions},
    {"--column-vectors", kConventions}, {"--column-major", kConventions}, {"--row-major", kConventions},
    {"--4x4", kConventions}, {"--canonical", kConventions}, {"--xyz-angles", kConventions},
    {"--frame", kConventions}, {"--to-preset", kOutputConventions}, {"--to-order", kOutputConventions},
    {"--to-radians", kOutputConventions}, {"--to-degrees", kOutputConventions},
    {"--to-scalar-last", kOutputConventions}, {"--to-scalar-first", kOutputConventions},
    {"--to-row-vectors", kOutputConventions}, {"--to-column-vectors", kOutputConventions},
    {"--to-column-major", kOutputConventions}, {"--to-row-major", kOutputConventions},
    {"--to-frame", kOutputFrame}, {"--pose", kPose}, {"--input", kRecordsIn}, {"--format", kRecordsIn},
    {"--delimiter", kRecordsIn}, {"--header", kRecordsIn}, {"--columns", kRecordsIn},
    {"--threads", kRecordsIn}, {"--block-size", kRecordsIn}, {"--output", kRecordsOut},
    {"--output-format", kRecordsOut}, {"--to-columns", kRecordsOut},
    {"--headerless-output", kRecordsOut}, {"--unbuffered", kRecordsOut},
    {"--precision", kRecordsOut}, {"--exact", kRecordsOut}, {"--keep-going", kErrors}, {"--strict", kErrors},
    {"--continuous", kContinuity}, {"--time-column", kTime},
};

const char* reason(Capability c) {
  switch (c) {
    case kConventions: return "it reads and writes no rotations";
    case kOutputConventions: return "it writes no rotations";
    case kOutputFrame: return "it writes nothing in a frame";
    case kPose: return "it takes rotations only, not poses";
    case kRecordsIn: return "it reads no records (its values are given on the command line)";
    case kRecordsOut:
    case kTextOut: return "it writes no records";
    case kErrors: return "it reads no stream of records";
    case kContinuity: return "it writes no stream of rotations to keep continuous";
    case kTime: return "its records have no times";
  }
  return "";
}

}  // namespace

std::string not_taken(const std::string& flag) {
  for (const Taken& t : kTaken) {
    if (flag == t.flag) return reason(t.capability);
  }
  return {};
}

std::vector<std::string> command_values(CLI::App& cmd) {
  std::vector<std::string> values = cmd.remaining();
  for (const std::string& v : values) {
    if (looks_like_option(v)) throw UsageError("unknown option " + v);
  }
  return values;
}

void add_options(CLI::App& cmd, CommonOptions& o, unsigned caps) {
  const auto has = [caps](unsigned c) { return (caps & c) != 0; };
  const std::string conventions = "Conventions";
  if (has(kConventions)) {
    cmd.add_option("--preset", o.preset,
                   "A tool's conventions:" + preset_names() + " (orient presets); the flags below override it")
        ->type_name("NAME")
        ->group(conventions);
    cmd.add_option("--order", o.order,
                   "Euler sequence: xyz (default: R = Rz Ry Rx, angles x y z) ... zyz; "
                   "lower case extrinsic (fixed axes), upper case intrinsic (moving axes)")
        ->type_name("SEQ")
        ->group(conventions);
    cmd.add_flag("--radians", o.radians,
                 "Angles in radians (default degrees); a rotation vector is always radians")
        ->group(conventions);
    cmd.add_flag("--scalar-last", o.scalar_last, "Quaternions as x y z w (default w x y z)")
        ->group(conventions);
    cmd.add_flag("--scalar-first", o.scalar_first, "Quaternions as w x y z (the default)")
        ->group(conventions);
    cmd.add_flag("--row-vectors", o.row_vectors,
                 "Matrices act on row vectors, P' = P M: read and write the transpose")
        ->group(conventions);
    cmd.add_flag("--column-vectors", o.column_vectors, "Matrices act on column vectors, P' = M P (the default)")
        ->group(conventions);
    cmd.add_flag("--column-major", o.column_major,
                 "Matrix entries listed column by column (OpenGL memory order)")
        ->group(conventions);
    cmd.add_flag("--row-major", o.row_major, "Matrix entries listed row by row (the default)")
        ->group(conventions);
    cmd.add_flag("--4x4", o.homogeneous, "Write matrices as 4x4 homogeneous (16 values)")
        ->group(conventions);
    cmd.add_flag("--canonical", o.canonical, "Write quaternions with w >= 0")->group(conventions);
    cmd.add_flag("--xyz-angles", o.xyz_angles,
                 "Euler angles listed x y z whatever the sequence (Blender, Unity, three.js, "
                 "Godot), not in sequence order")
        ->group(conventions);
    cmd.add_option("--frame", o.frame,
                   "Coordinate frame of the values: where +x +y +z point (FLU, RUF, RDF, ENU, NED)")
        ->type_name("CODE")
        ->group(conventions);
  }
  if (has(kPose)) {
    cmd.add_flag("--pose", o.pose,
                 "Each rotation with a translation: tx ty tz then the rotation, or a 3x4 [R|t] "
                 "(KITTI) or 4x4 matrix")
        ->group(conventions);
  }

  const std::string output_side = "Conventions of the output (default: as the input's)";
  if (has(kOutputConventions)) {
    cmd.add_option("--to-preset", o.to_preset, "The output's tool conventions (orient presets)")
        ->type_name("NAME")
        ->group(output_side);
    cmd.add_option("--to-order", o.to_order, "Euler sequence of the output")
        ->type_name("SEQ")
        ->group(output_side);
    cmd.add_flag("--to-radians", o.to_radians, "Output angles in radians")->group(output_side);
    cmd.add_flag("--to-degrees", o.to_degrees, "Output angles in degrees")->group(output_side);
    cmd.add_flag("--to-scalar-last", o.to_scalar_last, "Output quaternions as x y z w")->group(output_side);
    cmd.add_flag("--to-scalar-first", o.to_scalar_first, "Output quaternions as w x y z")->group(output_side);
    cmd.add_flag("--to-row-vectors", o.to_row_vectors, "Output matrices for row vectors (the transpose)")
        ->group(output_side);
    cmd.add_flag("--to-column-vectors", o.to_column_vectors, "Output matrices for column vectors")
        ->group(output_side);
    cmd.add_flag("--to-column-major", o.to_column_major, "Output matrix entries column by column")
        ->group(output_side);
    cmd.add_flag("--to-row-major", o.to_row_major, "Output matrix entries row by row")->group(output_side);
  }
  if (has(kOutputFrame)) {
    cmd.add_option("--to-frame", o.to_frame, "The output's coordinate frame (needs --frame)")
        ->type_name("CODE")
        ->group(output_side);
  }

  const std::string output = "Input and output";
  if (has(kRecordsOut)) {
    cmd.add_option("--to-columns", o.to_columns,
                   "Output field names (CSV header, JSON members) of the output values, in order")
        ->type_name("LIST")
        ->group(output);
    cmd.add_option("--precision", o.precision,
                   "Digits after the point, rounded once from the double computed")
        ->type_name("N")
        ->check(CLI::Validator(
            [](std::string& v) -> std::string {
              return v.size() <= 2 && v.find_first_not_of("0123456789") == std::string::npos && !v.empty() &&
                             std::stoi(v) <= 17
                         ? std::string()
                         : "give 0 to 17 digits, not '" + v + "'";
            },
            "", ""))
        ->group(output);
    cmd.add_flag("--exact", o.exact,
                 "Write each double as computed, shortest round trip (default: a result within "
                 "7.1e-15 of its scale of a short decimal is written as it: 30, not 29.999999999999993)")
        ->group(output);
  }
  if (has(kRecordsIn)) {
    cmd.add_option("--input", o.input, "Read records from FILE (default standard input)")
        ->type_name("FILE")
        ->group(output);
  }
  if (has(kRecordsOut) || has(kTextOut)) {
    cmd.add_option("--output", o.output,
                   has(kRecordsOut) ? "Write records to FILE (default standard output)"
                                    : "Write to FILE (default standard output)")
        ->type_name("FILE")
        ->group(output);
  }
  const std::vector<std::string> formats = {"csv", "jsonl", "json", "text"};
  auto format_check = CLI::Validator(
      [formats](std::string& v) -> std::string {
        if (std::find(formats.begin(), formats.end(), v) != formats.end()) return {};
        return "unknown format '" + v + "'; one of csv, jsonl, json, text" + did_you_mean(v, formats);
      },
      "", "");
  if (has(kRecordsIn)) {
    cmd.add_option("--format", o.format, "Input format: csv jsonl json text (default: detected)")
        ->type_name("FORMAT")
        ->check(format_check)
        ->group(output);
  }
  if (has(kRecordsOut)) {
    cmd.add_option("--output-format", o.output_format,
                   "Output format: csv jsonl json text (default: the input's)")
        ->type_name("FORMAT")
        ->check(format_check)
        ->group(output);
  }
  if (has(kRecordsIn)) {
    cmd.add_option("--delimiter", o.delimiter,
                   "CSV field delimiter: a character, tab, or space for whitespace-separated "
                   "text (default: detected among , tab ; and spaces)")
        ->type_name("CHAR")
        ->check([](const std::string& d) {
          return io::parse_delimiter(d) ? std::string()
                                        : "--delimiter " + d + ": give one character, tab or space";
        })
        ->group(output);
    cmd.add_option("--header", o.header,
                   "The header line of a CSV input that has none (a chunk of a file), as the file "
                   "writes it; a first line equal to it is that header")
        ->type_name("LINE")
        ->check(CLI::Validator([](std::string& v) {
          return v.find_first_not_of(" \t") != std::string::npos && v.find_first_of("\r\n") == std::string::npos
                     ? std::string()
                     : "--header: give the header line, field names and delimiters, on one line";
        }, ""))
        ->group(output);
    cmd.add_option("--columns", o.columns,
                   "Input fields holding a rotation's values: names (qx,qy,qz,qw, read by name "
                   "when they are a rotation's), 1-based positions or ranges (5-8) in order; once per rotation of a record")
        ->allow_extra_args(false)
        ->type_name("LIST")
        ->group(output);
    cmd.add_option("--threads", o.threads,
                   "Convert a stream on N threads, 0 for every core (default 1); the output is "
                   "the same, in order; a command whose records depend on those before runs on one")
        ->type_name("N")
        ->check(CLI::Validator([](std::string& v) {
          return v.size() <= 4 && v.find_first_not_of("0123456789") == std::string::npos && std::stoul(v) <= 1024
                     ? std::string()
                     : "--threads " + v + ": give a number of threads from 1 to 1024, or 0 for every core";
        }, ""))
        ->group(output);
    cmd.add_option("--block-size", o.block_size,
                   "--threads: the bytes of input a thread takes at a time, in whole records (default 262144)")
        ->type_name("BYTES")
        ->check(CLI::Validator([](std::string& v) {
          return !v.empty() && v.size() <= 10 && v.find_first_not_of("0123456789") == std::string::npos &&
                         std::stoull(v) >= 1 && std::stoull(v) <= (1ULL << 30)
                     ? std::string()
                     : "--block-size " + v + ": give a number of bytes from 1 to 1073741824";
        }, ""))
        ->group(output);
  }
  if (has(kContinuity)) {
    cmd.add_flag("--continuous", o.continuous,
                 "Keep written streams continuous: each quaternion the sign, each Euler triple "
                 "the angles (whole turns, second solution) nearest the previous record's")
        ->group(output);
  }
  if (has(kRecordsOut)) {
    cmd.add_flag("--headerless-output", o.headerless_output,
                 "Write CSV without its header row, so that chunks' outputs concatenate")
        ->group(output);
    cmd.add_flag("--unbuffered", o.unbuffered,
                 "Write each record as soon as it is converted (always so on a terminal)")
        ->group(output);
  }
  if (has(kErrors)) {
    cmd.add_flag("--keep-going", o.keep_going,
                 "Report each invalid record, skip it and go on (exit status still 3)")
        ->group(output);
    cmd.add_flag("--strict", o.strict,
                 "Reject quaternions and matrices that need more than rounding to be a rotation")
        ->group(output);
  }
}

std::vector<io::ColumnGroup> column_groups(const std::vector<std::string>& columns) {
  std::vector<io::ColumnGroup> groups;
  for (const std::string& c : columns) {
    std::string error;
    std::optional<io::ColumnGroup> g = io::parse_column_group(c, error);
    if (!g) throw UsageError("--columns " + c + ": " + error);
    for (std::size_t k = 0; k < g->positions.size(); ++k) {
      for (std::size_t j = 0; j < k; ++j) {
        if (g->positions[j] == g->positions[k]) {
          throw UsageError("--columns " + c + ": field " + std::to_string(g->positions[k]) + " is given twice");
        }
      }
    }
    for (const io::ColumnGroup& other : groups) {
      for (std::size_t p : g->positions) {
        if (std::find(other.positions.begin(), other.positions.end(), p) != other.positions.end()) {
          throw UsageError("--columns " + c + ": field " + std::to_string(p) + " is in another group too");
        }
      }
      for (const std::string& n : g->names) {
        if (std::find(other.names.begin(), other.names.end(), n) != other.names.end()) {
          throw UsageError("--columns " + c + ": field " + n + " is in another group too");
        }
      }
    }
    groups.push_back(std::move(*g));
  }
  return groups;
}

CLI::Option* add_rep_option(CLI::App& cmd, const std::string& flag, Rep& rep, const std::string& help,
                            bool written) {
  std::vector<std::string> names;
  for (const RepInfo& r : written ? reps() : readable_reps()) names.emplace_back(r.name);
  // Names only (never the enum's numbers), and a message of orient's own.
  return cmd.add_option(flag, rep, help)
      ->type_name("REP")
      ->transform(CLI::Validator(
          [names](std::string& value) -> std::string {
            std::string lower = value;
            for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            if (const std::optional<Rep> r = parse_rep(lower); r && std::find(names.begin(), names.end(), lower) != names.end()) {
              value = std::to_string(static_cast<int>(*r));
              return {};
            }
            std::string list;
            for (const std::string& n : names) list.append(list.empty() ? "" : ", ").append(n);
            return "unknown representation '" + value + "'; one of " + list + did_you_mean(value, names);
          },
          "", ""));
}

}  // namespace orient::cli
