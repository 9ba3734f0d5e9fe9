// The conversion hub: every representation to and from the unit quaternion, under the
// conventions of the command line. `convert` and every <a>2<b> command are decode + encode.
#pragma once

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
enum class Rep { euler, quat, mat, axis, rotvec, all };

/// "euler", "quat", "mat", "axis", "rotvec"; nullopt for anything else.
std::optional<Rep> parse_rep(std::string_view name);
std::string_view rep_name(Rep rep);

/// How values are written. A command has one for its input and one for its output: the
/// flags set both, so one set serves a pipeline, and the --to- flags change the output's.
struct Convention {
  EulerOrder order;                       // --order, default xyz (extrinsic)
  bool xyz_angles = false;                // --xyz-angles: Euler angles listed x y z, not in
                                          // sequence order (Blender, Unity, three.js, Godot);
                                          // Tait-Bryan sequences only
  bool rpy_names = false;                 // Tait-Bryan angles named roll pitch yaw, for the
                                          // angles about x, y and z (ROS, aerospace)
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

  /// Normalised / projected by more than rounding (kRoundingTolerance) would explain.
  bool renormalised() const { return std::abs(quat_norm - 1) > kRoundingTolerance; }
  bool projected() const { return orthogonality_error > kRoundingTolerance; }
};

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
inline constexpr Rep kAllParts[] = {Rep::quat, Rep::mat, Rep::euler, Rep::axis, Rep::rotvec};

/// "w x y z", "3 angles (xyz)", ...: what the values are, for messages and help.
std::string describe_values(Rep rep, const Convention& conv);

/// The names of the values of `rep` in records with named fields, in the order the values
/// are listed (SPEC.md): quat w x y z (x y z w with --scalar-last); mat m11 m12 ... m33,
/// or m11 ... m44 for count 16, column by column with --column-major; euler alpha beta
/// gamma (the angles in sequence order), or x y z with xyz_angles, or roll pitch yaw
/// (each angle named by its axis) with rpy_names; axis ax ay az angle;
/// rotvec rx ry rz.
std::vector<std::string> field_names(Rep rep, const Convention& conv, std::size_t count);

/// Other names tools give the fields of field_names(rep, conv, count), in the same order,
/// lower case: qw qx qy qz for a quaternion (a prefix such as q_, quat_ or orientation.
/// is matched by the reader); roll pitch yaw and rx ry rz for the angles about x, y and z
/// of a Tait-Bryan sequence (none for proper Euler, whose first and third axes are one);
/// rvx rvy rvz for a rotation vector.
std::vector<std::vector<std::string>> field_aliases(Rep rep, const Convention& conv);

/// The 3x3 rotation part of 9 or 16 matrix values as listed under `conv` (row-major or
/// --column-major, --row-vectors transposed), as the lecture's p' = M p matrix, before
/// any check of orthogonality. Throws InvalidValue for a 4x4 that is not a pure rotation.
Mat3 matrix_from_values(std::span<const double> values, const Convention& conv);

/// The unit quaternion of `values` read as `rep`. Throws InvalidValue (with the index of
/// the offending value where there is one) for a wrong count, a NaN or infinity, a zero
/// quaternion, a zero axis with a non-zero angle, a reflection, a singular matrix, a matrix
/// far from orthogonal (kOrthogonalityLimit) or a 4x4 matrix that is not a pure rotation.
/// A non-unit quaternion is normalised and a slightly non-orthogonal matrix replaced by the
/// nearest rotation; `notes` says by how much.
Quat decode(Rep rep, std::span<const double> values, const Convention& conv, Notes& notes);

/// Appends the values of unit quaternion q written as `rep` to `out`.
void encode(Rep rep, const Quat& q, const Convention& conv, std::vector<double>& out,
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

/// Appends pose p written as `rep` under `conv` (12 or, with --4x4, 16 matrix values);
/// without conv.pose, encode() of its rotation alone.
void encode_pose(Rep rep, const Pose& p, const Convention& conv, std::vector<double>& out,
                 Notes& notes);

}  // namespace orient
