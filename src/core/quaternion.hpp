// Quaternion algebra as in the lecture: q = (s, u) = w + xi + yj + zk.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/constants.hpp"
#include "core/libm.hpp"
#include "core/types.hpp"

namespace orient {

/// q1 q2 = (s1 s2 - u1.u2, s1 u2 + s2 u1 + u1 x u2), the Hamilton product.
Quat product(const Quat& a, const Quat& b);
/// The product of rotations: a rotation (unit to rounding, not renormalised: a long chain
/// of them is the caller's to normalize).
UnitQuat product(const UnitQuat& a, const UnitQuat& b);

/// (s, -u).
Quat conjugate(const Quat& q);
/// The inverse rotation, exactly.
UnitQuat conjugate(const UnitQuat& q);

/// |q| = sqrt(q qbar), exact for components of any finite size (no overflow past 1e154,
/// no underflow below 1e-154).
double norm(const Quat& q);

/// |v|, exact for components of any finite size, like norm().
double length(const Vec3& v);

/// qbar / |q|^2. Precondition: q is not zero, otherwise throws InvalidValue.
Quat inverse(const Quat& q);
/// The inverse rotation (qbar / |q|^2, as inverse(Quat), so its rounding is the same).
UnitQuat inverse(const UnitQuat& q);

/// q / |q|. Precondition: q is not zero (every finite non-zero q has a direction, however
/// large or small its components), otherwise throws InvalidValue.
UnitQuat normalize(const Quat& q);

/// q / |q| for q within rounding of unit length (a product of unit quaternions), by one
/// Newton step for 1/|q|: q (3 - |q|^2) / 2, whose error is O((|q|^2 - 1)^2). No square
/// root and no division: this is on the hot path of every conversion. A q whose |q|^2 is
/// within kUnitSquaredNoise of 1 is returned unchanged.
/// Precondition: | |q|^2 - 1 | < 1e-8; use normalize() otherwise.
inline UnitQuat renormalize(const Quat& q) {
  const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  // Within one ulp of 1, |q|^2 cannot tell a unit quaternion from its rounding: leave
  // q as it is (so (sqrt 1/2, sqrt 1/2, 0, 0) keeps its correctly rounded components).
  if (std::abs(n2 - 1) <= kUnitSquaredNoise) return UnitQuat::assume(q);
  const double f = (3 - n2) / 2;
  return UnitQuat::assume({q.w * f, q.x * f, q.y * f, q.z * f});
}

/// The representative of {q, -q} with w > 0, or with w = 0 and the first non-zero
/// vector component positive.
Quat canonical(const Quat& q);
UnitQuat canonical(const UnitQuat& q);

/// (cos(angle/2), sin(angle/2) e_axis): rotation by `angle` about coordinate axis 0, 1 or 2.
UnitQuat axis_rotation(int axis, double angle, AngleUnit unit);

/// R_q(v) = vector part of q (0, v) q^-1 = ((s^2 - u.u) v + 2u (u.v) + 2s (u x v)) / |q|^2.
/// Precondition: q is a unit quaternion to rounding (|q|^2 neither overflows nor underflows).
Vec3 rotate(const UnitQuat& q, const Vec3& v);

/// The angle in radians, in [0, pi], of the rotation taking a to b (q and -q alike).
/// Precondition: a and b are unit quaternions.
double angle_between(const UnitQuat& a, const UnitQuat& b);

/// q = swing twist: the twist a turn about the unit `axis`, the swing about an axis
/// perpendicular to it (Blender's Quaternion.to_swing_twist, Unreal's FQuat::ToSwingTwist).
/// With q taken as w >= 0, twist = (w, (v.a) a) / t with t = |(w, v.a)|, so its angle
/// 2 atan2(v.a, w) is in [-pi, pi], and swing = q twist^-1 = (t, ...) has w >= 0. When t
/// is below kSwingTwistSingular the swing is a half turn (about an axis perpendicular to
/// `axis`), every twist fits, and the twist is the identity with swing = q (as Blender's
/// and Unreal's); `singular` says so.
/// Precondition: q a unit quaternion, axis a unit vector.
struct SwingTwist {
  UnitQuat swing;
  UnitQuat twist;
  double angle;  // of the twist, radians, in [-pi, pi]
  bool singular;
};
SwingTwist swing_twist(const UnitQuat& q, const Vec3& axis);

/// sin and cos of an angle, exact at multiples of 90 degrees when given in degrees
/// (cos 90 = 0, not 6.1e-17), so that integer-degree inputs give exact zeros. Inline:
/// euler2quat calls it three times a record.
struct SinCos {
  double sin;
  double cos;
};
inline SinCos sincos(double angle, AngleUnit unit) {
  constexpr double kSqrtHalf = 0.70710678118654752440;   // sqrt(1/2)
  constexpr double kSqrt3Half = 0.86602540378443864676;  // sqrt(3)/2
  if (unit == AngleUnit::radians) {
    const libm::SinCosPair sc = libm::sincos(angle);
    return {sc.sin, sc.cos};
  }
  // Reduce to [-45, 45] degrees exactly (fmod and the subtraction of a multiple of 90 are
  // exact in binary floating point), then rotate by the quadrant. fmod is slow, and angles
  // within one turn need none.
  const double r = std::abs(angle) <= 360.0 ? angle : std::fmod(angle, 360.0);
  // Any nearby quadrant will do: the remainder stays exact and within 45 degrees (+ulps).
  // (Rounded by truncation: nearbyint is a library call on baseline x86-64.)
  const double scaled = r * (1.0 / 90.0);
  const int quadrant = static_cast<int>(scaled + std::copysign(0.5, scaled));
  const double rem_degrees = r - 90.0 * quadrant;
  double s, c;
  // 30 and 45 degrees, the homework angles, correctly rounded (sin of the rounded pi/4 is
  // one ulp below sqrt(1/2), and sin of the rounded pi/6 is one ulp below 0.5).
  if (std::abs(rem_degrees) == 45) {
    s = std::copysign(kSqrtHalf, rem_degrees);
    c = kSqrtHalf;
  } else if (std::abs(rem_degrees) == 30) {
    s = std::copysign(0.5, rem_degrees);
    c = kSqrt3Half;
  } else {
    const double rem = rem_degrees * (kPi / 180.0);
    s = libm::sin_small(rem);  // |rem| <= pi/4 and some ulps: the kernels, no reduction
    c = libm::cos_small(rem);
  }
  // By the quadrant (two's complement: -1 & 3 = 3): (s, c), (c, -s), (-s, -c), (-c, s).
  // By bit masks, not a switch (random angles make its branch a coin toss, which cost more
  // than the sines) nor tables (a store and a load on the path of every angle): an odd
  // quadrant swaps s and c, quadrants 2 and 3 negate the sine, 1 and 2 the cosine. A sign
  // flipped is a product with -1, exactly, -0 for 0 included.
  const auto q = static_cast<std::uint64_t>(quadrant) & 3;
  const std::uint64_t swap = 0 - (q & 1);  // all ones in an odd quadrant
  const std::uint64_t sb = libm::bits(s), cb = libm::bits(c);
  const std::uint64_t first = (sb & ~swap) | (cb & swap), second = (cb & ~swap) | (sb & swap);
  return {libm::from_bits(first ^ ((q >> 1) << 63)), libm::from_bits(second ^ (((q ^ (q >> 1)) & 1) << 63))};
}

}  // namespace orient
