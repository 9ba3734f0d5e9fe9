// Why an answer differs: the convention mix-ups of rotation homework, as readings of the
// same numbers under other conventions.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/representation.hpp"

namespace orient {

/// The default tolerance of `check`, degrees: an answer rounded to 3 decimals is within it
/// in every representation (a quaternion so rounded is at most 0.115 degrees off, a matrix
/// 0.06, Euler angles in radians 0.09, in degrees 0.002).
inline constexpr double kCheckToleranceDegrees = 0.15;

/// The default translation tolerance of `check --pose`, in the translation's units: both
/// translations rounded to 3 decimals are at most sqrt(3) * 0.0005 = 0.00087 off each,
/// 0.0017 apart.
inline constexpr double kCheckToleranceDistance = 0.002;

/// One way of reading the given numbers: the mistake that reads them so (empty for the
/// numbers as given), and the rotation they then are.
struct Reading {
  std::string mistake;
  UnitQuat q;
};

/// The numbers as given, then each single mistake of the list in SPEC's homework tools:
/// the inverse (conjugate); for quaternions scalar-last read as scalar-first or back; for
/// matrices the transpose (row- versus column-vector convention, or column-major memory);
/// for angles degrees read as radians or back; for Euler angles intrinsic and extrinsic
/// swapped, the angles in reverse order, and every other sequence. Readings that are not
/// rotations (a zero quaternion, say) are left out.
std::vector<Reading> readings(Rep rep, std::span<const double> values, const Convention& conv);

/// What a wrong answer is when it is no rotation at all, or nullopt when it is one within
/// `rounding` (half a unit of the last digit given; 0 for exact values): "not a unit
/// quaternion (|q| = 2)", "a reflection, not a rotation: determinant -1", "not a rotation
/// matrix (columns 1 and 2 are not orthogonal: dot 0.31)". Euler angles, axis-angle and
/// rotation vectors are rotations whatever their values.
std::optional<std::string> not_a_rotation(Rep rep, std::span<const double> values, const Convention& conv,
                                          double rounding);

/// The slips no convention explains, each as a reading of the numbers with it undone: one
/// value with the wrong sign, two values swapped, and for a matrix one row or one column
/// with its signs changed ("value 3 (y) with the wrong sign", "m12 and m21 swapped").
std::vector<Reading> slips(Rep rep, std::span<const double> values, const Convention& conv);

/// When exactly one of the answer's values is off from `want` written as `rep` under
/// `conv` (by more than `value_tolerance`; a quaternion compared with the sign nearer the
/// answer's, Euler angles up to whole turns): "beta is wrong: expected 30".
std::optional<std::string> one_value_wrong(Rep rep, std::span<const double> values, const UnitQuat& want,
                                           const Convention& conv, double value_tolerance);

/// How many degrees apart two rotations are (q == -q).
double degrees_apart(const UnitQuat& a, const UnitQuat& b);

/// A bound, in degrees, on how far rounding to `decimals` places moves a rotation given in
/// `rep` (0 decimals: integers, taken as exact). Used to say "consistent with rounding".
double rounding_degrees(Rep rep, int decimals, const Convention& conv);

/// check's verdict on one answer: how far apart it is from the expected rotation, whether
/// that is within the tolerance, and the mistake that explains a mismatch.
struct Verdict {
  double degrees = 0;
  bool same = false;
  std::string mistake;         // empty when none explains it; "a; or b" when several do
  double mistake_degrees = 0;  // how far apart the answer read so is; -1: a slip, not a reading
  double distance = 0;         // poses: between the translations
};

/// The verdict on `given` (read as `given_rep`) against `expected` (as `expected_rep`),
/// both under `conv`, within `tolerance_degrees`. A mismatch is explained by every single
/// convention mistake (readings) that makes it vanish, tried on the answer's numbers and
/// then on the question's; failing those, by the one slip (slips, one_value_wrong) that
/// does, when exactly one does. Precondition: `expected` is a rotation.
Verdict judge(Rep expected_rep, std::span<const double> expected, Rep given_rep, std::span<const double> given,
              const Convention& conv, double tolerance_degrees);

/// judge() for poses (conv.pose): the rotations judged as rotations, the translations by
/// their distance within `distance_tolerance`; an answer that is the whole inverse pose
/// (world-to-camera for camera-to-world) is named.
Verdict judge_pose(Rep expected_rep, std::span<const double> expected, Rep given_rep, std::span<const double> given,
                   const Convention& conv, double tolerance_degrees, double distance_tolerance);

/// check's rule for an answer rounded to `decimals` places (1 to 6): right when each of
/// its values is the expected value rounded to those places, give or take one in the last
/// place (rounding along the way leaves that; two or more is wrong), after the
/// representation's equivalences: q and -q; Euler angle sets of the same rotation (the
/// sequence's second solution, whole turns); an axis and angle reversed (-u, -theta) or
/// the other way round (-u, 360 - theta), whole turns; a rotation vector the other way
/// round. The values are compared as written, before any normalisation or projection,
/// so a wrong entry of a matrix is never absorbed: it is named.
struct RoundingVerdict {
  bool right = false;
  std::vector<double> expected;    // as the answer lists them, in the form nearest the answer
  std::vector<std::size_t> wrong;  // the values more than a place off
};
RoundingVerdict judge_rounded(Rep rep, std::span<const double> given, int decimals, const UnitQuat& want,
                              const Convention& conv);

/// An interpretation of both sides of `identify`: command-line flags, and whether the
/// answer is the inverse of the input.
struct Interpretation {
  std::string flags;  // "--scalar-last --order ZYX", or "" for the defaults
  bool inverse = false;
  double degrees = 0;  // how far the two sides then are apart
  double distance = 0;  // and, for poses, their translations
};

/// Every interpretation of the flags that matter for `input_rep` and `answer_rep` (all 24
/// Euler orders, degrees and radians, both quaternion orders, transposed and column-major
/// matrices), with and without the inverse, under which the input's rotation is the
/// answer's within `tolerance_degrees`; best first (closest, then fewest flags). With
/// `pose`, both sides are poses (--pose), read under each interpretation with their
/// translations, which must be within `distance_tolerance` too (the inverse: T^-1).
std::vector<Interpretation> identify(Rep input_rep, std::span<const double> input,
                                     Rep answer_rep, std::span<const double> answer,
                                     double tolerance_degrees, bool pose = false,
                                     double distance_tolerance = 0);

}  // namespace orient
