// The conversion hub: every representation to and from the unit quaternion, under the
// conventions of the command line. `convert` and every <a>2<b> command are decode + encode.
//
// A representation is one entry of a descriptor table (RepInfo, reps()): what it is
// called, how many values it takes and how they are named and listed, its conversion each
// way, how its written values are kept continuous and what homework mistakes read them
// otherwise. Everything that loops over representations (the commands and their help,
// completions, field names, continuity, check's diagnoses) loops over that table.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/constants.hpp"
#include "core/euler.hpp"
#include "core/frame.hpp"
#include "core/pose.hpp"
#include "core/types.hpp"

namespace orient {

/// `all` is written, never read: every representation at once (--to all), in the order
/// quat, mat, euler, axis, rotvec.
enum class Rep { euler, quat, mat, axis, rotvec, mrp, all };

/// How values are written. A command has one for its input and one for its output: the
/// flags set both, so one set serves a pipeline, and the --to- flags change the output's.
struct Convention {
  EulerOrder order;                       // --order, default xyz (extrinsic)
  bool xyz_angles = false;                // --xyz-angles: Euler angles listed x y z, not in
                                          // sequence order (Blender, Unity, three.js, Godot);
                                          // Tait-Bryan sequences only
  bool rpy_names = false;                 // Tait-Bryan angles named roll pitch yaw, for the
                                          // angles about x, y and z (ROS, aerospace)
  std::array<int, 3> listed_axes{0, 1, 2};  // with xyz_angles, the axis of each listed angle:
                                          // x y z, or Unreal's FRotator (pitch yaw roll) y z x
  unsigned negated_axes = 0;              // bit k: the angles about axis k are listed negated
                                          // (Unreal's pitch and roll turn left-handed)
  AngleUnit unit = AngleUnit::degrees;    // --radians: Euler angles and the axis-angle angle
  bool scalar_last = false;               // --scalar-last: x y z w
  bool row_vectors = false;               // --row-vectors: matrices are the transpose (P' = P R)
  bool column_major = false;              // --column-major: entries listed column by column
  bool homogeneous = false;               // --4x4: write 16 entries (input accepts 9 or 16)
  bool canonical = false;                 // --canonical: write quaternions with w >= 0
  bool pose = false;                      // --pose: each rotation with a translation (Pose)
  /// --frame: the coordinate frame the values are given in. decode() returns rotations in
  /// the reference frame and encode() takes them so, when a frame is set; none: no change.
  std::optional<Frame> frame;
};

/// What decoding and encoding noticed, for the caller to report. Nothing here is an error.
struct Notes {
  double quat_norm = 1;             // norm of an input quaternion before normalisation
  double orthogonality_error = 0;   // max |M^T M - I| of an input matrix before projection
  bool gimbal_lock = false;         // written Euler angles had their third angle set to 0
  const char* caveat = nullptr;     // a choice an operation made where the answer is not
                                    // unique (swing-twist at a half-turn swing), said once

  /// Normalised / projected by more than rounding (kRoundingTolerance) would explain.
  bool renormalised() const { return std::abs(quat_norm - 1) > kRoundingTolerance; }
  bool projected() const { return orthogonality_error > kRoundingTolerance; }
};

/// The most values one rotation is listed as (a 4x4 matrix), and one pose.
inline constexpr std::size_t kMaxListed = 16;

/// Values that stand for the same rotation in more than one way: q and -q; Euler angles
/// up to whole turns (and a sequence's second solution); an axis and angle reversed or
/// the other way round, up to whole turns; a rotation vector the other way round.
/// --continuous chooses among the first two (the others are left as computed), and check
/// compares an answer with the expected value up to each.
enum class Equivalence { none, sign, turns, axis_turns, reversed_vector, shadow };

/// What values must satisfy, beyond being finite, to be a rotation: a unit norm (a
/// quaternion, normalised when it is near one), orthogonality (a matrix, projected), or
/// nothing (every angle set, axis and vector is a rotation). check judges answers by it.
enum class Constraint { none, unit_norm, orthogonal };

/// A reading of an answer's numbers under another convention: the mistake that reads them
/// so, and the convention and values that then hold (check's diagnoses).
struct Misreading {
  std::string mistake;
  Convention conv;
  std::vector<double> values;
};

/// One representation. Between the values as listed under a Convention and the
/// representation's own values (canonical: Euler angles in sequence order, w x y z, the
/// nine entries row by row for column vectors, ax ay az angle, rx ry rz), `unlist` and
/// `list` do the listing; `decode` and `encode` the conversion (in the values' own frame
/// and unit).
struct RepInfo {
  Rep rep;
  std::string_view name;                 // "quat": --from, --to, the <a>2<b> commands
  std::string_view title;                // "unit quaternions", for help
  std::span<const std::size_t> counts;   // values read (mat: 9 or 16); written: counts[0],
                                         // or the last with --4x4
  std::size_t canonical_count;           // the representation's own values: 3, 4, 9
  bool matrix;                           // entries of a matrix: a pose is [R|t]
  Equivalence equivalence;
  Constraint constraint;
  /// listed -> canonical; throws InvalidValue (with the index) for a 4x4 that is no rotation.
  void (*unlist)(std::span<const double> listed, const Convention& conv, double* canonical);
  /// canonical -> listed (output_count values).
  void (*list)(const double* canonical, const Convention& conv, double* listed);
  /// Whether values listed under `conv` are the canonical ones as they are (no step
  /// between: the common case, which decode and encode take straight).
  bool (*as_own)(const Convention& conv);
  /// The unit quaternion of the canonical values; throws InvalidValue for a zero
  /// quaternion, a reflection, a matrix far from orthogonal, a zero axis with an angle.
  UnitQuat (*decode)(const double* canonical, const Convention& conv, Notes& notes);
  /// The canonical values of unit quaternion q.
  void (*encode)(const UnitQuat& q, const Convention& conv, double* canonical, Notes& notes);
  /// The field names of `count` listed values (see field_names).
  std::vector<std::string> (*names)(const Convention& conv, std::size_t count);
  /// Other families of names tools give the same fields, each a full list in the same
  /// order, lower case (qw qx qy qz; roll pitch yaw; rvx rvy rvz); none: empty.
  std::vector<std::vector<std::string>> (*families)(const Convention& conv);
  /// "4 values (w x y z)": what the listed values are, for messages and help.
  std::string (*describe)(const Convention& conv);
  /// "quaternion (w x y z)": the label of its line in --to all's text.
  std::string (*label)(const Convention& conv);
  /// The scale of each listed value (types.hpp), for the cleaning of written numbers.
  void (*scales)(const Convention& conv, std::vector<Scale>& out);
  // Homework (core/diagnose): which flags change how the values read ...
  bool uses_order, uses_unit, uses_scalar_order;  // (and `matrix`: the layout flags)
  /// ... the single mistakes that read the same numbers otherwise ...
  std::vector<Misreading> (*misreadings)(std::span<const double> values, const Convention& conv);
  /// ... and how far (radians) rounding every value by `half` can move the rotation.
  double (*rounding_radians)(double half, const Convention& conv);
  /// 90 degrees about z, as listed by default: the <a>2<b> help examples.
  std::string_view example;
};

/// Every representation that is read (the order of --help), then `all`.
std::span<const RepInfo> reps();
/// The representations that are read and written alone: reps() without `all`.
std::span<const RepInfo> readable_reps();
const RepInfo& info(Rep rep);

/// "euler", "quat", "mat", "axis", "rotvec", "mrp", "all"; nullopt for anything else.
std::optional<Rep> parse_rep(std::string_view name);
std::string_view rep_name(Rep rep);

/// The numbers of values a representation takes: {3}, {4}, or {9, 16} for matrices.
std::span<const std::size_t> value_counts(Rep rep);

/// Whether `rep` takes `n` values (one of value_counts(rep)).
bool takes_count(Rep rep, std::size_t n);

/// The value counts of `rep` under `conv`: value_counts(rep), or for a pose (conv.pose)
/// tx ty tz then the rotation's values (6 or 7), or a matrix [R|t] of 12 (3x4: 4x3 for
/// row vectors) or 16 values.
std::span<const std::size_t> value_counts(Rep rep, const Convention& conv);
bool takes_count(Rep rep, std::size_t n, const Convention& conv);

/// The number of values encode() writes for `rep` (a matrix: 16 with --4x4).
std::size_t output_count(Rep rep, const Convention& conv);

/// A half turn in `unit` (180 or pi): the scale of angles.
double half_turn(AngleUnit unit);

/// The scales (types.hpp) of the values encode_pose(rep, ..., conv) writes, in its order,
/// a translation's entries at `translation`: a vector's length for a computed one, exact
/// for one copied from the input (convert), which comes out as the same doubles.
std::vector<Scale> value_scales(Rep rep, const Convention& conv,
                                Scale translation = Scale{Scale::Kind::vector, 0.0});

/// The representations `all` writes, in its order.
inline constexpr Rep kAllParts[] = {Rep::quat, Rep::mat, Rep::euler, Rep::axis, Rep::rotvec, Rep::mrp};

/// "w x y z", "3 angles (xyz)", ...: what the values are, for messages and help.
std::string describe_values(Rep rep, const Convention& conv);

/// The names of the values of `rep` in records with named fields, in the order the values
/// are listed (SPEC.md): quat w x y z (x y z w with --scalar-last); mat m11 m12 ... m33,
/// or m11 ... m44 for count 16, column by column with --column-major; euler alpha beta
/// gamma (the angles in sequence order), or x y z with xyz_angles, or roll pitch yaw
/// (each angle named by its axis) with rpy_names; axis ax ay az angle;
/// rotvec rx ry rz. A pose's translation is tx ty tz, first (a matrix: its m14 m24 m34).
std::vector<std::string> field_names(Rep rep, const Convention& conv, std::size_t count);

/// Other families of names tools give the rotation fields of field_names(rep, conv, count),
/// each a full list in the same order, lower case: qw qx qy qz for a quaternion (a prefix
/// such as q_, quat_ or orientation. is matched by the reader); roll pitch yaw and rx ry
/// rz for the angles about x, y and z of a Tait-Bryan sequence (none for proper Euler,
/// whose first and third axes are one); rvx rvy rvz for a rotation vector. Of a rotation
/// alone (a pose's translation is a family of its own: position_families()).
std::vector<std::vector<std::string>> field_families(Rep rep, const Convention& conv);

/// The names tools give a position (a pose's translation), each family x y z in order:
/// tx ty tz, px py pz, x y z (read with a prefix that says position: pos_, position.,
/// p_RS_R_, translation.).
std::vector<std::vector<std::string>> position_families();

/// The 3x3 rotation part of 9 or 16 matrix values as listed under `conv` (row-major or
/// --column-major, --row-vectors transposed), as the lecture's p' = M p matrix, before
/// any check of orthogonality. Throws InvalidValue for a 4x4 that is not a pure rotation.
Mat3 matrix_from_values(std::span<const double> values, const Convention& conv);

/// Where the sequence's n-th Euler angle is listed under `c` (n, or with xyz_angles the
/// place of its axis in `listed_axes`) and the sign it is listed with (negated_axes).
/// Every reader and writer of listed angles goes through it.
struct EulerSlot {
  std::size_t at;
  double sign;
};
EulerSlot euler_slot(const Convention& c, std::size_t n);

/// "listed x y z", "listed y z x, the angles about x and y negated", or "" (sequence order).
std::string euler_listing_words(const Convention& c);

/// The representation's own values (RepInfo) of `values` listed under `conv`: Euler
/// angles in sequence order, w x y z, the nine entries for column vectors row by row. For
/// explain, which shows each step of decode(). Throws InvalidValue as decode() does for a
/// wrong count, a non-finite value or a 4x4 that is not a pure rotation.
std::vector<double> canonical_values(Rep rep, std::span<const double> values, const Convention& conv);

/// The unit quaternion of `values` read as `rep`. Throws InvalidValue (with the index of
/// the offending value where there is one) for a wrong count, a NaN or infinity, a zero
/// quaternion, a zero axis with a non-zero angle, a reflection, a singular matrix, a matrix
/// far from orthogonal (kOrthogonalityLimit) or a 4x4 matrix that is not a pure rotation.
/// A non-unit quaternion is normalised and a slightly non-orthogonal matrix replaced by the
/// nearest rotation; `notes` says by how much.
UnitQuat decode(Rep rep, std::span<const double> values, const Convention& conv, Notes& notes);

/// Appends the values of unit quaternion q written as `rep` to `out`.
void encode(Rep rep, const UnitQuat& q, const Convention& conv, std::vector<double>& out,
            Notes& notes);

/// The pose of `values`: without conv.pose, decode()'s rotation with t = 0; with it (its
/// counts), the translation first, then the rotation as
/// decode() reads it; a matrix [R|t], 4x4 with last row 0 0 0 1 (last column for row
/// vectors). Throws InvalidValue as decode() does, with the index in `values`, and for a
/// 4x4 whose last row is not 0 0 0 1 or a 3x3 part with a scale (the scale named when it
/// is uniform). The translation is copied, and with a frame only permuted and negated, so
/// it comes out as the same doubles.
Pose decode_pose(Rep rep, std::span<const double> values, const Convention& conv, Notes& notes);

/// The rotation's values of a pose's `values` (conv.pose counts), as `rep` lists a
/// rotation alone under `conv`: after tx ty tz, or a matrix's 3x3 part as 9 values in the
/// same layout. For what reads rotations' values (check's readings of mistakes).
std::vector<double> pose_rotation_values(Rep rep, std::span<const double> values, const Convention& conv);

/// The translation of a pose's `values` (conv.pose counts) as listed, in the values' frame.
Vec3 pose_translation_values(Rep rep, std::span<const double> values, const Convention& conv);

/// Appends pose p written as `rep` under `conv` (12 or, with --4x4, 16 matrix values);
/// without conv.pose, encode() of its rotation alone.
void encode_pose(Rep rep, const Pose& p, const Convention& conv, std::vector<double>& out,
                 Notes& notes);

}  // namespace orient
