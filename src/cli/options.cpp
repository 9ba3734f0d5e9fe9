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

std::vector<std::string> preset_list();  // (the value lists, below)
std::string join(const std::vector<std::string>& words, const char* between);

const Preset& preset_of(const std::string& flag, const std::string& name) {
  if (const Preset* p = find_preset(name)) return *p;
  throw UsageError(flag + " " + name + ": expected one of " + join(preset_list(), " ") +
                   " (orient presets says what each sets)");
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
  const char* section = nullptr;  // the man page's section: conventions, options, records, times
  const char* man = nullptr;      // its entry there (roff; @values@: the kind's names), or
                                  // nullptr: documented with the option before it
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
}  // namespace

TimeUnit time_unit_of(const CommonOptions& o, const std::string& written, std::string_view time, bool* inferred) {
  const std::string& name = !o.time_unit.empty() ? o.time_unit : written;
  if (!name.empty()) return parse_time_unit(name).value_or(TimeUnit::s);  // (both checked)
  const std::string_view digits = time.starts_with('-') || time.starts_with('+') ? time.substr(1) : time;
  if (digits.size() >= 18 && digits.find_first_not_of("0123456789") == std::string_view::npos) {
    if (inferred != nullptr) *inferred = true;
    return TimeUnit::ns;
  }
  return TimeUnit::s;
}

CommonOptions time_first_in_columns(const CommonOptions& o) {
  CommonOptions common = o;
  if (!common.columns.empty() && !o.time_column.empty()) {
    std::string& g = common.columns.front();
    if (g.substr(0, g.find(',')) != o.time_column) g.insert(0, o.time_column + ",");
  }
  return common;
}

namespace {

std::string check_time_unit(const std::string& v) {
  if (parse_time_unit(v)) return "";
  return "unknown time unit '" + v + "'; one of " + join(time_unit_list(), ", ") + did_you_mean(v, time_unit_list());
}
std::string check_time_column(const std::string& v) {
  return time_column_of(v) ? "" : "give a field's name or its 1-based position, not '" + v + "'";
}

using O = CommonOptions;
const OptionRow kOptions[] = {
    {.name = "--preset", .groups = kConventions, .type = "PRESET",
     .doc = "A tool's conventions (orient presets); the flags below override it",
     .field = &O::preset, .section = "conventions",
     .man = R"man(The conventions of one tool (see
.B Presets
below and
.BR "orient presets" ):
the Euler sequence and how its angles are listed and named, the quaternion order, the
matrix layout and the coordinate frame. Every convention flag given with it overrides
what it sets, wherever it stands on the line.)man"},
    {.name = "--order", .groups = kConventions, .type = "SEQ",
     .doc = "Euler sequence: xyz (default: R = Rz Ry Rx, angles x y z) ... zyz; lower case extrinsic (fixed axes), upper case intrinsic (moving axes)",
     .field = &O::order, .section = "conventions",
     .man = R"man(One of @values@.
Lower case is extrinsic (rotations about the fixed axes), upper case intrinsic (about
the moving axes), exactly as scipy's Rotation.from_euler.
The default
.B xyz
is the lecture's R(\(*hx, \(*hy, \(*hz) = Rz(\(*hz) Ry(\(*hy) Rx(\(*hx), angles given
\(*hx \(*hy \(*hz.
Intrinsic
.B XYZ
(a, b, c) is Rx(a) Ry(b) Rz(c), OpenGL's glRotatef(a,1,0,0) glRotatef(b,0,1,0)
glRotatef(c,0,0,1).
The axes names of transforms3d and ROS's tf.transformations are accepted as well, so that
a script ported from
.B euler_from_quaternion(q, axes='sxyz')
works unchanged: s (static frame) and the axes are orient's lower case sequence, r
(rotating frame) and the axes its upper case one, the angles in the same order
(transforms3d's euler2mat(ai, aj, ak, axes) takes ai about the first axis named):
.B sxyz
is
.BR xyz ,
.B szyx
is
.BR zyx ,
.B rzyx
is
.B ZYX
(yaw, pitch, roll),
.B rxyz
is
.BR XYZ ,
.B szxz
is
.BR zxz ,
and so for all 24 (tests/oracles against transforms3d itself). Angles read are the same
rotation; angles written are transforms3d's, but for two choices: for xzx, yxy and zyz
(either frame) transforms3d writes the middle angle in [\-180, 0] and orient in [0, 180],
the other solution (a \(+- 180, \-b, c \(+- 180); and at gimbal lock transforms3d sets the
angle of the last rotation of a static name, but the first listed of a rotating one, to 0,
where orient always writes the third listed as 0.
Output shows orient's own name.
Angles written: Tait\-Bryan first and third in (\-180, 180], middle in [\-90, 90];
proper Euler middle in [0, 180].
At gimbal lock (middle angle \(+-90 or 0 and 180) only the sum or difference of the
first and third angles is defined: the third is written as 0, with a warning.)man"},
    {.name = "--radians", .groups = kConventions, .type = nullptr,
     .doc = "Angles in radians (default degrees); a rotation vector is always radians",
     .field = &O::radians, .section = "conventions",
     .man = R"man(Euler angles and the axis\-angle angle in radians (default degrees).)man"},
    {.name = "--scalar-last", .groups = kConventions, .type = nullptr,
     .doc = "Quaternions as x y z w (default w x y z)",
     .field = &O::scalar_last, .section = "conventions",
     .man = R"man(Quaternions as x y z w, or as w x y z (the default; the flag undoes a preset's).)man"},
    {.name = "--scalar-first", .groups = kConventions, .type = nullptr,
     .doc = "Quaternions as w x y z (the default)",
     .field = &O::scalar_first, .section = "conventions",
     .man = nullptr},  // (with the option before it)
    {.name = "--row-vectors", .groups = kConventions, .type = nullptr,
     .doc = "Matrices act on row vectors, P' = P M: read and write the transpose",
     .field = &O::row_vectors, .section = "conventions",
     .man = R"man(Matrices act on row vectors, P\(aq = P M: read and write the transpose. The lecture's
printed R(\(*hx, \(*hy, \(*hz) is
.BR "orient euler2mat \-\-row\-vectors" .
.B \-\-column\-vectors
is the default, P\(aq = M P.)man"},
    {.name = "--column-vectors", .groups = kConventions, .type = nullptr,
     .doc = "Matrices act on column vectors, P' = M P (the default)",
     .field = &O::column_vectors, .section = "conventions",
     .man = nullptr},  // (with the option before it)
    {.name = "--column-major", .groups = kConventions, .type = nullptr,
     .doc = "Matrix entries listed column by column (OpenGL memory order)",
     .field = &O::column_major, .section = "conventions",
     .man = R"man(Matrix entries listed column by column (OpenGL's memory order), or row by row (the
default).)man"},
    {.name = "--row-major", .groups = kConventions, .type = nullptr,
     .doc = "Matrix entries listed row by row (the default)",
     .field = &O::row_major, .section = "conventions",
     .man = nullptr},  // (with the option before it)
    {.name = "--xyz-angles", .groups = kConventions, .type = nullptr,
     .doc = "Euler angles listed x y z whatever the sequence (Blender, Unity, three.js, Godot), not in sequence order",
     .field = &O::xyz_angles, .section = "conventions",
     .man = R"man(Euler angles listed x, y, z whatever the sequence, as Blender, Unity, three.js and Godot
store them, instead of in the order of the sequence letters: with
.BR "\-\-order zxy" ,
the values 30 45 60 are the angles about x, y and z, that is zxy's (60, 30, 45). For
Tait\-Bryan sequences only (a proper Euler sequence turns twice about one axis); named
fields are then x y z.)man"},
    {.name = "--frame", .groups = kConventions, .type = "FRAME",
     .doc = "Coordinate frame of the values: where +x +y +z point, a letter each of R/L U/D F/B or E/W N/S U/D; common ones",
     .field = &O::frame, .section = "conventions",
     .man = R"man(The coordinate frame the values are given in, named by where +x, +y and +z point, one
letter each of R/L (right, left), U/D (up, down), F/B (forward, back), as an asset sees
itself (its right, its up, the way its front faces):
.B LUF
an asset of glTF, three.js, Godot or Maya (its front faces +z, \-x is its right),
.B RUB
their cameras and OpenGL's (looking down \-z),
.B RUF
Unity's (the asset and the camera face +z),
.B FRU
Unreal's,
.B LBU
a Blender asset (it faces \-y, as Blender's Front view sees it),
.B RDF
OpenCV's camera,
.B FLU
a ROS body,
.B FRD
an aircraft's body; or of E/W, N/S, U/D for world frames
.RB ( ENU ,
.BR NED ),
read as a viewer facing north sees them (east is right, north ahead), so that ENU is
RFU. The presets' frames are the asset's, as the importers between the tools map them:
glTF to Unity negates x (UnityGLTF's CoordinateSpaceConversionScale (\-1, 1, 1),
glTFast), glTF to Blender is (x, \-z, y) (Blender's importer), glTF to three.js and
Godot is the identity, ROS to Unity (\-y, z, x) (Unity Robotics' ROS\-TCP\-Connector).
Where importers disagree, the other is a frame by name: UniGLTF and UniVRM read glTF's
front as \-z, a camera's (ReverseZ: negate z):
.BR "\-\-preset gltf \-\-frame RUB" ;
Unreal's glTF exporter swaps y and z (GLTFCoreUtilities::ConvertVector), which turns the
asset's front to glTF's \-x side:
.BR "\-\-to\-preset gltf \-\-to\-frame FUR" .
With
.BR \-\-to\-frame ,
rotations are re\-expressed in the output's frame, handedness included: R\(aq = B R B\(haT
for the signed permutation B between the frames (exact: only signs and places of
values change), and for
.BR rotate ,
points too: p\(aq = B p. A turn of +90 degrees about Unity's up is a turn of +90 about
Blender's \-z: the same turn, clockwise seen from above, in a left\-handed and a
right\-handed frame. Euler angles go through the rotation, in either handedness. A code
that is not three different axes of one family is a usage error.)man"},
    {.name = "--pose", .groups = kPose, .type = nullptr,
     .doc = "Each rotation with a translation: tx ty tz then the rotation, or a 3x4 [R|t] (KITTI) or 4x4 matrix",
     .field = &O::pose, .section = "conventions",
     .man = R"man(Each rotation travels with a translation, p\(aq = R p + t, as KITTI, TUM, evo and scipy's
RigidTransform write them. A matrix is 12 values, the 3x4 [R|t] row by row (KITTI), or
16, the 4x4 with the translation in the last column and the last row 0 0 0 1 (checked);
output is 12 values, or 16 with
.BR \-\-4x4 .
.B \-\-row\-vectors
and
.B \-\-column\-major
move the translation with the layout (for row vectors the 4x3 [R; t], translation last).
Every other representation is tx ty tz, then the rotation's values (TUM's order is
.BR "\-\-pose \-\-scalar\-last" :
tx ty tz qx qy qz qw). Named fields: m11 ... m34 (m11 ... m44), or tx ty tz and the
rotation's names. A translation that a command does not change is copied, so it comes
out as the same double; with
.B \-\-frame
it is permuted and its signs changed, as points are.
.BR convert ,
every
.IR a 2 b ,
.B inverse
(T\(ha\-1 = (R\(haT, \-R\(haT t)),
.B compose
(T1 T2 = (R1 R2, R1 t2 + t1)) and
.B rotate
(p\(aq = R p + t) take it, and so does
.BR interp :
the translation moves with the rotation at the same times, linearly for slerp, nlerp and
euler, and for squad along a cubic through the keyframes whose tangent at each keyframe
is the slope of the parabola through it and its neighbours (C1; uneven spacing allowed;
the chord's slope at the two ends).
.B check \-\-pose
compares the rotations in degrees and the translations by their distance, within
.BI \-\-distance\-tolerance " D"
(default 0.002, the translations rounded to 3 decimals), and names an answer that is the
whole inverse pose (world\-to\-camera for camera\-to\-world); in a stream each result
record is degrees, distance, same.
With
.BR "\-\-to all" ,
the translation comes first (a labelled line in text, a member
.B translation
in JSON, tx ty tz in CSV).
.B identify \-\-pose
reads both sides' translations under each interpretation (a transposed listing moves
the translation too) and names the inverse pose.
.B explain \-\-pose
says where the translation goes and explains the rotation's conversion, and for
.B compose
and
.B rotate
the product t = R1 t2 + t1 and R p + t. A 3x3 part with a uniform scale is an error that names the scale;
without
.BR \-\-pose ,
a 4x4 with a translation is an error that suggests it.)man"},
    {.name = "--4x4", .groups = kOutputConventions, .type = nullptr,
     .doc = "Write matrices as 4x4 homogeneous (16 values; 9 or 16 are read)",
     .field = &O::homogeneous, .section = "conventions",
     .man = R"man(Write matrices as 4x4 homogeneous, 16 values (9 or 16 are read either way).)man"},
    {.name = "--canonical", .groups = kOutputConventions, .type = nullptr,
     .doc = "Write quaternions with w >= 0",
     .field = &O::canonical, .section = "conventions",
     .man = R"man(Write quaternions with w \(>= 0 (and when w = 0, the first non\-zero component
positive). Without it the sign is whatever the mathematics gives.)man"},
    {.name = "--to-preset", .groups = kOutputConventions, .type = "PRESET",
     .doc = "The output's tool conventions (orient presets)",
     .field = &O::to_preset, .section = "conventions",
     .man = R"man(The output's tool conventions: the output starts from
.BR \-\-preset
and the flags, takes what this preset sets, and the
.B \-\-to\-
flags override it.
.B "orient convert \-\-from euler \-\-to euler \-\-preset blender \-\-to\-preset three"
moves Blender keyframes to three.js, axes included. A preset's frame changes the axes
only when the input has a frame too (its preset's or
.BR \-\-frame );
.B \-\-preset scipy \-\-to\-preset unity
changes the listing, not the axes.)man"},
    {.name = "--to-order", .groups = kOutputConventions, .type = "SEQ",
     .doc = "Euler sequence of the output",
     .field = &O::to_order, .section = "conventions",
     .man = R"man(The output's Euler sequence. With
.BR "interp \-\-method euler" ,
the angles are interpolated in the input's sequence and the rotation written in the
output's.)man"},
    {.name = "--to-radians", .groups = kOutputConventions, .type = nullptr,
     .doc = "Output angles in radians",
     .field = &O::to_radians, .section = "conventions",
     .man = R"man(The output's angle unit.)man"},
    {.name = "--to-degrees", .groups = kOutputConventions, .type = nullptr,
     .doc = "Output angles in degrees",
     .field = &O::to_degrees, .section = "conventions",
     .man = nullptr},  // (with the option before it)
    {.name = "--to-scalar-last", .groups = kOutputConventions, .type = nullptr,
     .doc = "Output quaternions as x y z w",
     .field = &O::to_scalar_last, .section = "conventions",
     .man = R"man(The output's quaternion order.)man"},
    {.name = "--to-scalar-first", .groups = kOutputConventions, .type = nullptr,
     .doc = "Output quaternions as w x y z",
     .field = &O::to_scalar_first, .section = "conventions",
     .man = nullptr},  // (with the option before it)
    {.name = "--to-row-vectors", .groups = kOutputConventions, .type = nullptr,
     .doc = "Output matrices for row vectors (the transpose)",
     .field = &O::to_row_vectors, .section = "conventions",
     .man = R"man(The output's matrix convention.)man"},
    {.name = "--to-column-vectors", .groups = kOutputConventions, .type = nullptr,
     .doc = "Output matrices for column vectors",
     .field = &O::to_column_vectors, .section = "conventions",
     .man = nullptr},  // (with the option before it)
    {.name = "--to-column-major", .groups = kOutputConventions, .type = nullptr,
     .doc = "Output matrix entries column by column",
     .field = &O::to_column_major, .section = "conventions",
     .man = R"man(The output's matrix memory order.)man"},
    {.name = "--to-row-major", .groups = kOutputConventions, .type = nullptr,
     .doc = "Output matrix entries row by row",
     .field = &O::to_row_major, .section = "conventions",
     .man = nullptr},  // (with the option before it)
    {.name = "--to-frame", .groups = kOutputFrame, .type = "FRAME",
     .doc = "The output's coordinate frame (needs --frame); common ones",
     .field = &O::to_frame, .section = "conventions",
     .man = R"man(The output's coordinate frame; needs the input's, from
.B \-\-frame
or a
.BR \-\-preset .)man"},
    {.name = "--time-column", .groups = kTime, .type = "NAME|N",
     .doc = "The time's field: a name, or a 1-based position (default: t, time or timestamp; the first value)",
     .field = &O::time_column, .check = check_time_column, .section = "times",
     .man = R"man(The field holding each record's time: its name, or its 1\-based position among the
values. Without it, a field named t, time or timestamp is the time, and a positional
record gives it first.)man"},
    {.name = "--time-unit", .groups = kTime, .type = "UNIT",
     .doc = "What the time field counts (default: the unit its name says, timestamp [ns], t_ms, frame; else s; frames: interp at its --fps); --dt is in seconds, --start --end --at in the field's unit, unless they carry one (10ms)",
     .field = &O::time_unit, .check = check_time_unit, .section = "times",
     .man = R"man(Says what the time field counts:
.BR s ,
.BR ms ,
.BR us ,
.B ns
or
.B frames
(at the rate
.B \-\-fps
gives). Without it, the time field's name says the unit when it carries one, as
EuRoC's
.B "#timestamp [ns]"
does: in brackets or parentheses
.RB ( "t[s]" ,
.BR "time (ms)" ),
or after an underscore
.RB ( timestamp_ns ,
.BR t_us );
a field named
.B frame
counts frames, and ROS's
.B rostopic echo \-p
column
.B %time
nanoseconds. A name that says no unit over times of 18 or more digits, which no clock in
seconds reaches (EuRoC's ground truth,
.BR #timestamp ),
reads them as nanoseconds, with a warning. Otherwise times are seconds. A duration,
.BR \-\-dt ,
is read in seconds and turned into the field's unit; the points of the file's clock,
.BR \-\-start ,
.B \-\-end
and
.BR \-\-at ,
are in the field's own unit, as copied from the file
.RB ( "\-\-start 1403636580258555392"
under
.BR "#timestamp [ns]" );
either may carry a unit of its own
.RB ( 10ms ,
.BR 0.5s ,
.BR 1000000ns ,
.BR 1/12s ),
and a field of frames takes frames (a time in seconds there needs the rate,
.BR \-\-fps ).
.B "\-\-time\-unit ns \-\-fps 100"
samples a nanosecond log every 10^7 ns;
.B "\-\-time\-unit frames \-\-fps 24 \-\-to\-fps 12"
samples frames 1, 3, 5, ... of a 24 fps animation starting at frame 1 (the times stay
its frame numbers).)man"},
    {.name = "--to-columns", .groups = kRecordsOut, .type = "LIST",
     .doc = "Output field names (CSV header, JSON members) of the output values, in order",
     .field = &O::to_columns, .section = "conventions",
     .man = R"man(The names of the output values in named records (CSV header, JSON members), in order;
a nested JSON rotation is then written flat under them. Two flags of a pair at once
(\-\-to\-radians \-\-to\-degrees) are a usage error.)man"},
    {.name = "--precision", .groups = kRecordsOut, .type = "N",
     .doc = "Digits after the point, rounded once from the double computed",
     .field = &O::precision, .check = check_precision, .section = "options",
     .man = R"man(Write N digits after the point (0 to 17), rounded once from the computed double. The
default is described under NUMBERS below. \-0 is never written.)man"},
    {.name = "--exact", .groups = kRecordsOut, .type = nullptr,
     .doc = "Write each double as computed, shortest round trip (default: a result within 7.1e-15 of its scale of a short decimal is written as it: 30, not 29.999999999999993)",
     .field = &O::exact, .section = "options",
     .man = R"man(Write every number as the shortest text that reads back to the very double computed
(29.999999999999993, 2.220446049250313e\-16), not the decimal it stands for (NUMBERS
below). Contradicts
.BR \-\-precision .)man"},
    {.name = "--input", .groups = kRecordsIn, .type = "FILE",
     .doc = "Read records from FILE (default standard input)",
     .field = &O::input, .section = "options",
     .man = R"man(Read records from FILE instead of standard input.
Values given on the command line are the record, and nothing is read: with them,
.BR \-\-input ,
.BR \-\-format ,
.BR \-\-delimiter ,
.BR \-\-header ,
.BR \-\-columns ,
.B \-\-threads
and
.B \-\-block\-size
are a usage error (status 2), not ignored.)man"},
    {.name = "--output", .groups = kRecordsOut | kTextOut, .type = "FILE",
     .doc = "Write to FILE (default standard output)",
     .field = &O::output, .section = "options",
     .man = R"man(Write records to FILE instead of standard output.)man"},
    {.name = "--format", .groups = kRecordsIn, .type = "FORMAT",
     .doc = "Input format (default: detected)",
     .field = &O::format, .check = check_format, .section = "records",
     .man = R"man(Read FORMAT (@values@) instead of detecting it.)man"},
    {.name = "--output-format", .groups = kRecordsOut, .type = "FORMAT",
     .doc = "Output format (default: the input's)",
     .field = &O::output_format, .check = check_format, .section = "records",
     .man = R"man(Write FORMAT. From a named record to text, the pass\-through fields are dropped.)man"},
    {.name = "--delimiter", .groups = kRecordsIn, .type = "CHAR",
     .doc = "CSV field delimiter: a character, tab, or space for whitespace-separated text (default: detected among , tab ; and spaces)",
     .field = &O::delimiter, .check = check_delimiter, .section = "records",
     .man = R"man(The CSV field delimiter:
.BR , ,
.B tab
or
.BR ; ,
or any one character;
.B space
reads whitespace\-separated text. Detected by default from the first data line: a tab or
.B ;
outside quotes when it has one (neither is ever part of a number, and
.B ;
is what spreadsheets that write decimal commas use), else a comma; runs of spaces are text.
The output keeps the input's delimiter unless
.B \-\-output\-format
changes the format. Decimal commas are never guessed: a field such as 0,966 is not a
number, and the message says that a decimal comma may be why.)man"},
    {.name = "--header", .groups = kRecordsIn, .type = "LINE",
     .doc = "The header line of a CSV input that has none (a chunk of a file), as the file writes it; a first line equal to it is that header",
     .field = &O::header, .check = check_header, .section = "records",
     .man = R"man(The header line of a CSV input that has none, as the file writes it (its names, its
delimiter, its quotes): a chunk of a file cut by Spark, GNU parallel or
.BR split ,
told the file's first line. The input is read as CSV, its delimiter taken from LINE
unless
.B \-\-delimiter
is given, and its records are named by LINE as a first line would name them (a pass\-through
field, a family's names, what
.B \-\-columns
names). A first line equal to LINE is that header itself, so the chunk that holds it
needs nothing else; any other first line is a record. Names that read no rotation are a
usage error (status 2), before any record is read. Line numbers in messages are the
chunk's own. With
.BR \-\-headerless\-output ,
the outputs of the chunks, the first with its header and the rest without, concatenate
to the output of one process on the whole file (examples/spark_pipe.py,
examples/parallel.sh). A chunk of no records writes nothing, as a file of only a header
does.)man"},
    {.name = "--columns", .groups = kRecordsIn, .type = "LIST",
     .doc = "Input fields holding a rotation's values: names (qx,qy,qz,qw, read by name when they are a rotation's), 1-based positions or ranges (5-8) in order; once per rotation of a record",
     .field = &O::columns, .section = "records",
     .man = R"man(The input fields holding one rotation's values, in the order the command takes them:
names (a CSV header's, a JSON object's members:
.BR "\-\-columns qx,qy,qz,qw" ),
or 1\-based positions and ranges in any format
.RB ( "\-\-columns 5\-8" ,
.BR "\-\-columns 2,3,4" ;
a range may run backwards, 8\-5), not both in one group. The other fields pass through in
place, in every format, text included:
.B orient quat2euler \-\-scalar\-last \-\-columns 5\-8 < traj.tum
writes timestamp tx ty tz and the three angles on each line. Given more than once, each
group is one rotation converted in place (every joint of a BVH frame line), checked and
reported on its own; groups may not share a field. The output fields of a group under a
header keep its names' common prefix and suffix
.RB ( field.orientation.x ...
becomes
.BR field.orientation.alpha ...;
.B w1 x1 y1 z1
becomes
.BR "alpha1 beta1 gamma1" ).
One JSON member holding an array of numbers is a group by itself, written back nested in
its place: glTF's
.B \-\-scalar\-last \-\-columns rotation .
It may also stand among numbers, its values in its place
.RB ( "interp \-\-columns time,orientation,fov"
for
.BR {"time":0,"orientation":[1,0,0,0],"fov":40} ):
written back, the numbers before and after it are members again and the output values
between them are nested in it. One group holds one such member at most.
In JSON, names may be member paths into objects
.RB ( "\-\-columns pose.orientation.x,pose.orientation.y,pose.orientation.z,pose.orientation.w" ,
.BR "\-\-columns pose.q" ):
the output is written inside the same object, in the place of the rotation's members,
and every other member stays as it was. Written to CSV, a nested rotation's fields are
named by their path
.RB ( pose.orientation.alpha ...),
and what else the member held follows as one JSON field under the member's name.
Without
.BR \-\-columns ,
a positional record with more values than the command takes is invalid, and the message
suggests the positions that would fit.)man"},
    {.name = "--threads", .groups = kRecordsIn, .type = "N",
     .doc = "Convert a stream on N threads, 0 for every core (default 1); the output is the same, in order; a command whose records depend on those before runs on one",
     .field = &O::threads, .check = check_threads, .section = "records",
     .man = R"man(Convert a stream on N threads (0: one a core; default 1). One thread reads the input
until the first record is written (a CSV header read, the output's shape set), then cuts
the rest into blocks of whole records (a quoted CSV field or a bracketed matrix spanning
lines stays in one block); N threads convert the blocks, each as one thread would, and
the first writes their output in input order, at most 2N blocks in flight, so memory
stays flat. The output, the messages and the exit status are those of one thread, byte
for byte, with
.B \-\-keep\-going
or without (a bad record stops the output after every record before it; the blocks after
it are dropped); a closed pipe ends the run at once. A read that would wait (a slow pipe)
cuts a block at once, so the output keeps up with its input. Commands whose records
depend on the records before them run on one thread, and say so on standard error:
interp, mean, align, delta without
.BR \-\-reference ,
and every command under
.B \-\-continuous
or
.BR \-\-unbuffered ;
so is a JSON document read (JSON Lines, CSV and text are cut). A record longer than a
block and 2 MiB (a line without end) has the rest of the input read on one thread.)man"},
    {.name = "--block-size", .groups = kRecordsIn, .type = "BYTES",
     .doc = "--threads: the bytes of input a thread takes at a time, in whole records (default 262144)",
     .field = &O::block_size, .check = check_block_size, .section = "records",
     .man = R"man(With
.BR \-\-threads ,
the bytes of input a block holds, in whole records (default 262144: some thousands of
records, a millisecond or two of work, and within a core's cache; larger blocks were
slower, bench/README.md).)man"},
    {.name = "--continuous", .groups = kContinuity, .type = nullptr,
     .doc = "Keep written streams continuous: each quaternion the sign, each Euler triple the angles (whole turns, second solution) nearest the previous record's",
     .field = &O::continuous, .section = "options",
     .man = R"man(Keep a written stream of rotations continuous, record after record (per
.B \-\-columns
group): each quaternion is the sign, q or \-q, nearest the previous record's, so that
per\-component curves never flip; each Euler triple is, of all that give the rotation
(each angle plus or minus whole turns, and the sequence's second solution, (a + 180,
180 \- b, c + 180) for Tait\-Bryan and (a + 180, \-b, c + 180) for proper Euler), the one
nearest the previous: each angle is moved by whole turns to within a half turn of the
previous one, then of the two solutions the one with the smaller sum of differences is
written. That is what Blender's
.B Quaternion.to_euler(order, compatible)
does (source/blender/blenlib/intern/math_rotation.c, compatible_eul and
mat3_normalized_to_compatible_eulO); the oracle tests compare the two on long random
walks and through gimbal lock. Angles may then leave the ranges given under
.BR \-\-order .
The first record is written as it would be without the flag. Matrices are continuous
already; axis\-angle and rotation vectors are written as computed. With
.B \-\-to all
the quaternion and Euler parts are kept continuous. Contradicts
.BR \-\-canonical .)man"},
    {.name = "--headerless-output", .groups = kRecordsOut, .type = nullptr,
     .doc = "Write CSV without its header row, so that chunks' outputs concatenate",
     .field = &O::headerless_output, .section = "records",
     .man = R"man(Write CSV without its header row (the rows are the same, and checked against the names
they would have had). A usage error for any output other than CSV, which has no header
row to leave out.)man"},
    {.name = "--unbuffered", .groups = kRecordsOut, .type = nullptr,
     .doc = "Write each record as soon as it is converted (always so on a terminal)",
     .field = &O::unbuffered, .section = "records",
     .man = R"man(Write each record's output as soon as it is converted.)man"},
    {.name = "--keep-going", .groups = kErrors, .type = nullptr,
     .doc = "Report each invalid record, skip it and go on (exit status still 3)",
     .field = &O::keep_going, .section = "options",
     .man = R"man(Report each invalid record, skip it, go on; the exit status is still 3.)man"},
    {.name = "--strict", .groups = kStrict, .type = nullptr,
     .doc = "Reject quaternions and matrices that need more than rounding to be a rotation",
     .field = &O::strict, .section = "options",
     .man = R"man(Reject a quaternion whose norm, or a matrix whose orthogonality, is off by more than
rounding (1e\-3) instead of normalising it with a warning. Taken by the commands that
read quaternions or matrices; align and lookat (which read directions) and random refuse it.)man"},
};

// The --help heading of an option of these groups.
const char* heading(unsigned groups) {
  if ((groups & (kConventions | kPose)) != 0) return "Conventions";
  if ((groups & (kOutputConventions | kOutputFrame)) != 0) return "Conventions of the output (default: as the input's)";
  if ((groups & kTime) != 0) return "Times";
  if ((groups & (kRecordsOut | kTextOut | kContinuity)) != 0) return "Output";
  return "Input";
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

std::string man_entries(std::string_view section) {
  const auto roff = [](std::string_view flag) {
    std::string r;
    for (char c : flag) (c == '-' ? r += "\\-" : r += c);
    return r;
  };
  std::string out;
  const std::size_t n = std::size(kOptions);
  for (std::size_t k = 0; k < n; ++k) {
    const OptionRow& row = kOptions[k];
    if (row.man == nullptr || section != row.section) continue;
    out += ".TP\n";
    if (k + 1 < n && kOptions[k + 1].man == nullptr) {  // a pair: --scalar-last, --scalar-first
      out += ".BR " + roff(row.name) + " \", \" " + roff(kOptions[k + 1].name) + "\n";
    } else if (row.type != nullptr) {
      out += ".BI " + roff(row.name) + " \" " + row.type + "\"\n";
    } else {
      out += ".B " + roff(row.name) + "\n";
    }
    std::string text = row.man;
    if (const std::size_t at = text.find("@values@"); at != std::string::npos) {
      const ValueKind* kind = value_kind(row.type);
      text.replace(at, 8, join(kind->values(), ", "));
    }
    out += text + "\n";
  }
  return out;
}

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
