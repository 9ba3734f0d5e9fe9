// Every tolerance orient uses, named once. Each is used where its precondition is checked.
#pragma once

#include <numbers>

namespace orient {

inline constexpr double kPi = std::numbers::pi;

/// Rounding tolerance: a quaternion whose norm differs from 1 by more than this, or a
/// matrix whose |M^T M - I| exceeds it, is still accepted (normalised or projected) but is
/// reported as a warning, or rejected under --strict. Homework answers rounded to 3 or more
/// decimals stay within it.
inline constexpr double kRoundingTolerance = 1e-3;

/// Sums of squares within this range were computed without overflow (a square past
/// DBL_MAX) or a loss to underflow that matters (a square below DBL_MIN loses at most
/// 5e-324, negligible against a sum of 1e-290); outside it a length is computed scaled by
/// the largest component. Only the all-zero quaternion is a zero quaternion.
inline constexpr struct {
  double min = 1e-290;
  double max = 1.7976931348623157e308;  // DBL_MAX: a finite sum did not overflow
} kSafeSquares;

/// A matrix with max |M^T M - I| above this is not a rotation at all ("far from
/// orthogonal"). Loose enough for two-decimal homework printouts (the lecture's airplane
/// matrix is 0.03 off), tight enough to refuse a scaled or sheared matrix.
inline constexpr double kOrthogonalityLimit = 0.1;

/// Within one ulp of 1 (DBL_EPSILON), |q|^2 cannot tell a unit quaternion from its
/// rounding: (sqrt 1/2, sqrt 1/2, 0, 0) correctly rounded has |q|^2 = 1 + 2.2e-16, and
/// renormalising it would only move its components by rounding noise. Beyond it (the
/// product (0.5000000000000001, ...) of R(90, 90, 0) has 1 + 4.4e-16) it is corrected.
inline constexpr double kUnitSquaredNoise = 2.220446049250313e-16;

/// How far from 1 the |q|^2 of a UnitQuat may be (core/types.hpp): rounding, a few ulps per
/// operation since the last normalisation, with room for a chain of products; also
/// renormalize()'s precondition.
inline constexpr double kUnitAssumed = 1e-8;

/// Below this |M^T M - I| a matrix is orthogonal to double precision and is not projected.
inline constexpr double kOrthogonalEpsilon = 1e-13;

/// Middle Euler angle within this (radians) of a singular value is gimbal lock: the third
/// angle is set to 0. Setting it moves the rotation by at most about this angle, so the
/// written angles still reproduce the rotation to 1e-12.
inline constexpr double kGimbalLockTolerance = 1e-12;

/// Swing-twist: when |(w, v.a)| (the cosine of half the swing's angle) is below this, the
/// swing is a half turn to within 2e-12 radians and the twist is rounding noise: the
/// identity is taken, and the swing (q itself) leans off the perpendicular by at most this.
inline constexpr double kSwingTwistSingular = 1e-12;

/// lookat: an up vector whose part perpendicular to the direction is below this (of unit
/// vectors) is parallel to it, and the roll about the direction is not determined.
inline constexpr double kLookAtParallel = 1e-12;

/// Default output (without --exact): a written value within kCleanTolerance times its
/// scale (core's Scale: 1 for a unit quaternion's components, a matrix's entries and an
/// axis; a half turn for angles, pi for a rotation vector; a vector's length for translations
/// and rotated points) of a decimal with no digit below 10^(floor(log10 scale) - kCleanDigits)
/// is printed as that decimal: 29.999999999999993 degrees as 30, 2.2e-16 as 0.
/// 2^-47 is 32 ulps of the scale: the rounding of a conversion or a few products, which
/// the cleaned value does not add to beyond that bound, far inside the 1e-12 every result
/// is promised to. A decimal with 10 digits below the scale is still short (12.3456789
/// degrees; 0.7071067812), and a value that is not near one is printed exactly (the
/// chance that rounding noise puts it within the tolerance of one is 2^-46 S / step,
/// 1.4e-4 to 1.4e-3 as the grid's step is S 10^-10 to S 10^-11).
inline constexpr double kCleanTolerance = 0x1p-47;
inline constexpr int kCleanDigits = 10;

/// Jacobi's eigen solver (core/average) gives eigenvalues of a 4x4 to a few ulps of its
/// largest. Two quaternions' mean (Markley): when the gap between the two largest
/// eigenvalues of M, over the total weight, is below this, the top eigenvector is not
/// determined (two rotations equally the mean; mean warns).
inline constexpr double kMeanUndetermined = 1e-12;
/// Aligning vectors (Horn): a gap between the two largest eigenvalues below this times
/// |a||b| leaves the rotation undetermined (one pair, or pairs along one line).
inline constexpr double kAlignUndetermined = 1e-9;
/// Two unit vectors whose dot product is within this of -1 are opposite: the rotation
/// between them is a half turn about any perpendicular axis (a cross product that small
/// has no direction).
inline constexpr double kOppositeDot = 1e-15;
/// Polar decomposition (nearest_rotation): a Newton step that moves the columns less than
/// this has reached double precision.
inline constexpr double kPolarConverged = 1e-15;
/// check and identify: readings of an answer whose rotations are within this (degrees) are
/// the same reading found twice, and two interpretations within it are equally close;
/// interp: a keyframe's Euler angles within it of its rotation's are on the samples' branch.
inline constexpr double kSameReadingDegrees = 1e-9;
/// check's rounding verdict: a given value within (1 + this) of a rounding unit of the
/// expected one rounded is rounded correctly (the unit 10^-k is not exact in binary).
inline constexpr double kRoundingUnitSlack = 1e-9;
/// explain: a quaternion whose norm is within this of 1 is shown as unit, without the
/// division by |q| (which changes it only by rounding).
inline constexpr double kShownUnit = 1e-12;

}  // namespace orient
