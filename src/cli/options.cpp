#include "cli/options.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <type_traits>
#include <variant>

#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "core/keyframes.hpp"
#include "core/preset.hpp"
#include "core/times.hpp"
#include "io/format.hpp"

namespace orient::cli {

namespace {

EulerOrder euler_order(const std::string& flag, const std::string& text) {
  const std::optional<EulerOrder> o = parse_euler_order(text);
  if (!o) {
    std::string extrinsic;  // the table's sequences, lower case (the intrinsic ones are upper case)
    for (const EulerOrder& e : all_euler_orders()) {
      if (!e.intrinsic) extrinsic.append(e.name()).append(" ");
    }
    throw UsageError(flag + " " + text + ": expected one of " + extrinsic +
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

// ---- The values options take: each kind's names, from the table that defines them ----

template <class Range, class Name>
std::vector<std::string> names_of(const Range& range, Name name) {
  std::vector<std::string> v;
  for (const auto& item : range) v.emplace_back(name(item));
  return v;
}
const auto as_is = [](auto n) { return n; };

std::vector<std::string> order_names() {
  return names_of(all_euler_orders(), [](const EulerOrder& o) { return o.name(); });
}
std::vector<std::string> preset_list() {
  return names_of(presets(), [](const Preset& p) { return p.name; });
}
std::vector<std::string> rep_names() {
  return names_of(reps(), [](const RepInfo& r) { return r.name; });
}
std::vector<std::string> format_list() { return names_of(io::format_names(), as_is); }
std::vector<std::string> frame_list() { return names_of(named_frames(), as_is); }
std::vector<std::string> time_unit_list() { return names_of(time_unit_names(), as_is); }
std::vector<std::string> method_list() { return names_of(method_names(), as_is); }

constexpr ValueKind kValueKinds[] = {
    {"SEQ", order_names},  {"PRESET", preset_list},   {"REP", rep_names},       {"FORMAT", format_list},
    {"FRAME", frame_list}, {"UNIT", time_unit_list}, {"METHOD", method_list}, {"FILE", nullptr},
};

std::string join(const std::vector<std::string>& words, const char* between) {
  std::string s;
  for (const std::string& w : words) s.append(s.empty() ? "" : between).append(w);
  return s;
}

// ---- The shared options: one row each ----

using Field = std::variant<bool CommonOptions::*, std::string CommonOptions::*, int CommonOptions::*,
                           unsigned CommonOptions::*, std::size_t CommonOptions::*,
                           std::vector<std::string> CommonOptions::*>;

struct OptionRow {
  const char* name;   // "--radians"
  unsigned groups;    // taken by a command with any of these capabilities
  const char* type;   // the value's kind (kValueKinds) or "N", "LIST" ...; nullptr: a flag
  const char* doc;    // the line of --help (a value kind's names are appended)
  Field field;
  std::string (*check)(const std::string& value) = nullptr;  // "": good, else the message
};

bool whole_number_in(const std::string& v, unsigned long long lo, unsigned long long hi) {
  unsigned long long n = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  return !v.empty() && ec == std::errc() && end == v.data() + v.size() && n >= lo && n <= hi;
}

std::string check_precision(const std::string& v) {
  return whole_number_in(v, 0, 17) ? "" : "give 0 to 17 digits, not '" + v + "'";
}
std::string check_threads(const std::string& v) {
  return whole_number_in(v, 0, 1024) ? ""
                                     : "give a number of threads from 1 to 1024, or 0 for every core, not '" + v + "'";
}
std::string check_block_size(const std::string& v) {
  return whole_number_in(v, 1, 1ULL << 30) ? "" : "give a number of bytes from 1 to 1073741824, not '" + v + "'";
}
std::string check_delimiter(const std::string& d) {
  return io::parse_delimiter(d) ? "" : "give one character, tab or space, not '" + d + "'";
}
std::string check_header(const std::string& v) {
  return v.find_first_not_of(" \t") != std::string::npos && v.find_first_of("\r\n") == std::string::npos
             ? ""
             : "give the header line, field names and delimiters, on one line";
}
std::string check_format(const std::string& v) {
  if (io::parse_format(v)) return "";
  return "unknown format '" + v + "'; one of " + join(format_list(), ", ") + did_you_mean(v, format_list());
}
std::string check_time_unit(const std::string& v) {
  if (parse_time_unit(v)) return "";
  return "unknown time unit '" + v + "'; one of " + join(time_unit_list(), ", ") + did_you_mean(v, time_unit_list());
}
std::string check_time_column(const std::string& v) {
  return time_column_of(v) ? "" : "give a field's name or its 1-based position, not '" + v + "'";
}

using O = CommonOptions;
const OptionRow kOptions[] = {
    {"--preset", kConventions, "PRESET", "A tool's conventions (orient presets); the flags below override it", &O::preset},
    {"--order", kConventions, "SEQ",
     "Euler sequence: xyz (default: R = Rz Ry Rx, angles x y z) ... zyz; lower case extrinsic (fixed axes), "
     "upper case intrinsic (moving axes)",
     &O::order},
    {"--radians", kConventions, nullptr, "Angles in radians (default degrees); a rotation vector is always radians",
     &O::radians},
    {"--scalar-last", kConventions, nullptr, "Quaternions as x y z w (default w x y z)", &O::scalar_last},
    {"--scalar-first", kConventions, nullptr, "Quaternions as w x y z (the default)", &O::scalar_first},
    {"--row-vectors", kConventions, nullptr, "Matrices act on row vectors, P' = P M: read and write the transpose",
     &O::row_vectors},
    {"--column-vectors", kConventions, nullptr, "Matrices act on column vectors, P' = M P (the default)",
     &O::column_vectors},
    {"--column-major", kConventions, nullptr, "Matrix entries listed column by column (OpenGL memory order)",
     &O::column_major},
    {"--row-major", kConventions, nullptr, "Matrix entries listed row by row (the default)", &O::row_major},
    {"--xyz-angles", kConventions, nullptr,
     "Euler angles listed x y z whatever the sequence (Blender, Unity, three.js, Godot), not in sequence order",
     &O::xyz_angles},
    {"--frame", kConventions, "FRAME",
     "Coordinate frame of the values: where +x +y +z point, a letter each of R/L U/D F/B or E/W N/S U/D; common ones",
     &O::frame},
    {"--pose", kPose, nullptr,
     "Each rotation with a translation: tx ty tz then the rotation, or a 3x4 [R|t] (KITTI) or 4x4 matrix", &O::pose},
    {"--4x4", kOutputConventions, nullptr, "Write matrices as 4x4 homogeneous (16 values; 9 or 16 are read)",
     &O::homogeneous},
    {"--canonical", kOutputConventions, nullptr, "Write quaternions with w >= 0", &O::canonical},
    {"--to-preset", kOutputConventions, "PRESET", "The output's tool conventions (orient presets)", &O::to_preset},
    {"--to-order", kOutputConventions, "SEQ", "Euler sequence of the output", &O::to_order},
    {"--to-radians", kOutputConventions, nullptr, "Output angles in radians", &O::to_radians},
    {"--to-degrees", kOutputConventions, nullptr, "Output angles in degrees", &O::to_degrees},
    {"--to-scalar-last", kOutputConventions, nullptr, "Output quaternions as x y z w", &O::to_scalar_last},
    {"--to-scalar-first", kOutputConventions, nullptr, "Output quaternions as w x y z", &O::to_scalar_first},
    {"--to-row-vectors", kOutputConventions, nullptr, "Output matrices for row vectors (the transpose)",
     &O::to_row_vectors},
    {"--to-column-vectors", kOutputConventions, nullptr, "Output matrices for column vectors", &O::to_column_vectors},
    {"--to-column-major", kOutputConventions, nullptr, "Output matrix entries column by column", &O::to_column_major},
    {"--to-row-major", kOutputConventions, nullptr, "Output matrix entries row by row", &O::to_row_major},
    {"--to-frame", kOutputFrame, "FRAME", "The output's coordinate frame (needs --frame); common ones", &O::to_frame},
    {"--time-column", kTime, "NAME|N",
     "The time's field: a name, or a 1-based position (default: t, time or timestamp; the first value)",
     &O::time_column, check_time_column},
    {"--time-unit", kTime, "UNIT",
     "What the time field counts (default s; frames: interp at its --fps); times given as options are in seconds unless "
     "they carry a unit (10ms) or the field counts frames",
     &O::time_unit, check_time_unit},
    {"--to-columns", kRecordsOut, "LIST",
     "Output field names (CSV header, JSON members) of the output values, in order", &O::to_columns},
    {"--precision", kRecordsOut, "N", "Digits after the point, rounded once from the double computed", &O::precision,
     check_precision},
    {"--exact", kRecordsOut, nullptr,
     "Write each double as computed, shortest round trip (default: a result within 7.1e-15 of its scale of a "
     "short decimal is written as it: 30, not 29.999999999999993)",
     &O::exact},
    {"--input", kRecordsIn, "FILE", "Read records from FILE (default standard input)", &O::input},
    {"--output", kRecordsOut | kTextOut, "FILE", "Write to FILE (default standard output)", &O::output},
    {"--format", kRecordsIn, "FORMAT", "Input format (default: detected)", &O::format, check_format},
    {"--output-format", kRecordsOut, "FORMAT", "Output format (default: the input's)", &O::output_format,
     check_format},
    {"--delimiter", kRecordsIn, "CHAR",
     "CSV field delimiter: a character, tab, or space for whitespace-separated text (default: detected among , "
     "tab ; and spaces)",
     &O::delimiter, check_delimiter},
    {"--header", kRecordsIn, "LINE",
     "The header line of a CSV input that has none (a chunk of a file), as the file writes it; a first line "
     "equal to it is that header",
     &O::header, check_header},
    {"--columns", kRecordsIn, "LIST",
     "Input fields holding a rotation's values: names (qx,qy,qz,qw, read by name when they are a rotation's), "
     "1-based positions or ranges (5-8) in order; once per rotation of a record",
     &O::columns},
    {"--threads", kRecordsIn, "N",
     "Convert a stream on N threads, 0 for every core (default 1); the output is the same, in order; a command "
     "whose records depend on those before runs on one",
     &O::threads, check_threads},
    {"--block-size", kRecordsIn, "BYTES",
     "--threads: the bytes of input a thread takes at a time, in whole records (default 262144)", &O::block_size,
     check_block_size},
    {"--continuous", kContinuity, nullptr,
     "Keep written streams continuous: each quaternion the sign, each Euler triple the angles (whole turns, "
     "second solution) nearest the previous record's",
     &O::continuous},
    {"--headerless-output", kRecordsOut, nullptr,
     "Write CSV without its header row, so that chunks' outputs concatenate", &O::headerless_output},
    {"--unbuffered", kRecordsOut, nullptr, "Write each record as soon as it is converted (always so on a terminal)",
     &O::unbuffered},
    {"--keep-going", kErrors, nullptr, "Report each invalid record, skip it and go on (exit status still 3)",
     &O::keep_going},
    {"--strict", kStrict, nullptr, "Reject quaternions and matrices that need more than rounding to be a rotation",
     &O::strict},
};

// The --help heading of an option of these groups.
const char* heading(unsigned groups) {
  if ((groups & (kConventions | kPose)) != 0) return "Conventions";
  if ((groups & (kOutputConventions | kOutputFrame)) != 0) return "Conventions of the output (default: as the input's)";
  if ((groups & kTime) != 0) return "Times";
  return "Input and output";
}

// Why a command without these groups does not take the option.
const char* reason(unsigned groups) {
  if ((groups & kConventions) != 0) return "it reads and writes no rotations";
  if ((groups & kOutputConventions) != 0) return "it writes no rotations";
  if ((groups & kOutputFrame) != 0) return "it writes nothing in a frame";
  if ((groups & kPose) != 0) return "it takes rotations only, not poses";
  if ((groups & kRecordsIn) != 0) return "it reads no records (its values are given on the command line)";
  if ((groups & (kRecordsOut | kTextOut)) != 0) return "it writes no records";
  if ((groups & kErrors) != 0) return "it reads no stream of records";
  if ((groups & kStrict) != 0) return "it reads no quaternions or matrices, which could need more than rounding";
  if ((groups & kContinuity) != 0) return "it writes no stream of rotations to keep continuous";
  if ((groups & kTime) != 0) return "its records have no times";
  return "";
}

// Whether the option's field holds other than its default (for stream_option).
bool given(const OptionRow& row, const CommonOptions& o) {
  static const CommonOptions defaults;
  return std::visit([&](auto field) { return !(o.*field == defaults.*field); }, row.field);
}

}  // namespace

const ValueKind* value_kind(std::string_view type) {
  for (const ValueKind& k : kValueKinds) {
    if (type == k.type) return &k;
  }
  return nullptr;
}

std::optional<std::size_t> time_column_of(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return std::size_t{0};
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (ec != std::errc() || end != text.data() + text.size() || n == 0) return std::nullopt;
  return n;
}

const char* CommonOptions::stream_option() const {
  for (const OptionRow& row : kOptions) {
    if (row.groups == kRecordsIn && given(row, *this)) return row.name;
  }
  return nullptr;
}

std::string not_taken(const std::string& flag) {
  for (const OptionRow& row : kOptions) {
    if (flag == row.name) return reason(row.groups);
  }
  return {};
}

void add_options(CLI::App& cmd, CommonOptions& o, unsigned caps) {
  for (const OptionRow& row : kOptions) {
    if ((row.groups & caps) == 0) continue;
    std::string doc = row.doc;
    const ValueKind* kind = row.type != nullptr ? value_kind(row.type) : nullptr;
    if (kind != nullptr && kind->values != nullptr) doc += ": " + join(kind->values(), " ");
    CLI::Option* opt = std::visit(
        [&](auto field) -> CLI::Option* {
          if constexpr (std::is_same_v<decltype(field), bool CommonOptions::*>) {
            return cmd.add_flag(row.name, o.*field, doc);
          } else {
            return cmd.add_option(row.name, o.*field, doc);
          }
        },
        row.field);
    opt->group(heading(row.groups));
    if (row.type != nullptr) opt->type_name(row.type);
    if (row.check != nullptr) {
      opt->check(CLI::Validator([check = row.check](std::string& v) { return check(v); }, "", ""));
    }
    if (std::holds_alternative<std::vector<std::string> CommonOptions::*>(row.field)) opt->allow_extra_args(false);
  }
}

std::vector<std::string> command_values(CLI::App& cmd) {
  std::vector<std::string> values = cmd.remaining();
  for (const std::string& v : values) {
    if (looks_like_option(v)) throw UsageError("unknown option " + v);
  }
  return values;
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

std::string rep_list(bool written) {
  std::string list;
  for (const RepInfo& r : written ? reps() : readable_reps()) list.append(list.empty() ? "" : " ").append(r.name);
  return list;
}

CLI::Option* add_rep_option(CLI::App& cmd, const std::string& flag, Rep& rep, const std::string& help,
                            bool written) {
  std::vector<std::string> names;
  for (const RepInfo& r : written ? reps() : readable_reps()) names.emplace_back(r.name);
  // The help's list from the table: "Representation read: euler quat ... (default quat)".
  const std::size_t paren = help.find(" (");
  const std::string text = help.substr(0, paren) + ": " + rep_list(written) +
                           (paren == std::string::npos ? "" : help.substr(paren));
  // Names only (never the enum's numbers), and a message of orient's own.
  return cmd.add_option(flag, rep, text)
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
