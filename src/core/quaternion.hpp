// Quaternion algebra as in the lecture: q = (s, u) = w + xi + yj + zk.
#pragma once

#include "core/types.hpp"

namespace orient {

/// q1 q2 = (s1 s2 - u1.u2, s1 u2 + s2 u1 + u1 x u2), the Hamilton product.
Quat product(const Quat& a, const Quat& b);

/// (s, -u).
Quat conjugate(const Quat& q);

/// |q| = sqrt(q qbar), exact for components of any finite size (no overflow past 1e154,
/// no underflow below 1e-154).
double norm(const Quat& q);

/// |v|, exact for components of any finite size, like norm().
double length(const Vec3& v);

/// qbar / |q|^2. Precondition: q is not zero, otherwise throws InvalidValue.
Quat inverse(const Quat& q);

/// q / |q|. Precondition: q is not zero (every finite non-zero q has a direction, however
/// large or small its components), otherwise throws InvalidValue.
Quat normalize(const Quat& q);

/// q / |q| for q within rounding of unit length (a product of unit quaternions), by one
/// Newton step for 1/|q|: q (3 - |q|^2) / 2, whose error is O((|q|^2 - 1)^2). No square
/// root and no division: this is on the hot path of every conversion. A q whose |q|^2 is
/// within kUnitSquaredNoise of 1 is returned unchanged.
/// Precondition: | |q|^2 - 1 | < 1e-8; use normalize() otherwise.
Quat renormalize(const Quat& q);

/// The representative of {q, -q} with w > 0, or with w = 0 and the first non-zero
/// vector component positive.
Quat canonical(const Quat& q);

/// (cos(angle/2), sin(angle/2) e_axis): rotation by `angle` about coordinate axis 0, 1 or 2.
Quat axis_rotation(int axis, double angle, AngleUnit unit);

/// R_q(v) = vector part of q (0, v) q^-1 = ((s^2 - u.u) v + 2u (u.v) + 2s (u x v)) / |q|^2.
/// Precondition: q is a unit quaternion to rounding (|q|^2 neither overflows nor underflows).
Vec3 rotate(const Quat& q, const Vec3& v);

/// The angle in radians, in [0, pi], of the rotation taking a to b (q and -q alike).
/// Precondition: a and b are unit quaternions.
double angle_between(const Quat& a, const Quat& b);

/// q = swing twist: the twist a turn about the unit `axis`, the swing about an axis
/// perpendicular to it (Blender's Quaternion.to_swing_twist, Unreal's FQuat::ToSwingTwist).
/// With q taken as w >= 0, twist = (w, (v.a) a) / t with t = |(w, v.a)|, so its angle
/// 2 atan2(v.a, w) is in [-pi, pi], and swing = q twist^-1 = (t, ...) has w >= 0. When t
/// is below kSwingTwistSingular the swing is a half turn (about an axis perpendicular to
/// `axis`), every twist fits, and the twist is the identity with swing = q (as Blender's
/// and Unreal's); `singular` says so.
/// Precondition: q a unit quaternion, axis a unit vector.
struct SwingTwist {
  Quat swing;
  Quat twist;
  double angle;  // of the twist, radians, in [-pi, pi]
  bool singular;
};
SwingTwist swing_twist(const Quat& q, const Vec3& axis);

/// sin and cos of an angle, exact at multiples of 90 degrees when given in degrees
/// (cos 90 = 0, not 6.1e-17), so that integer-degree inputs give exact zeros.
struct SinCos {
  double sin;
  double cos;
};
SinCos sincos(double angle, AngleUnit unit);

}  // namespace orient
