// Axis-angle (ax ay az angle) and rotation vector (axis times angle, radians).
#pragma once

#include "core/types.hpp"

namespace orient {

struct AxisAngle {
  Vec3 axis;     // unit length
  double angle;  // in [0, pi] radians
};

/// q = (cos(angle/2), sin(angle/2) axis/|axis|). The axis need not be unit length; a zero
/// axis with a zero angle is the identity. Precondition: the axis is non-zero unless the
/// angle is 0, otherwise throws InvalidValue.
UnitQuat axis_angle_to_quat(const Vec3& axis, double angle, AngleUnit unit);

/// The axis and angle of a unit quaternion, angle = 2 atan2(|u|, |w|) in [0, pi] (precise
/// near 0 and 180 degrees). The identity has axis (1, 0, 0) and angle 0, so the axis is
/// always unit length. At exactly 180 degrees, axis and -axis are the same rotation: the
/// axis of the canonical quaternion is returned.
AxisAngle quat_to_axis_angle(const UnitQuat& q);

/// q of the rotation vector r: angle |r| (radians) about r/|r|; r = 0 is the identity.
UnitQuat rotvec_to_quat(const Vec3& r);

/// angle * axis of quat_to_axis_angle: |r| in [0, pi].
Vec3 quat_to_rotvec(const UnitQuat& q);

/// q of the modified Rodrigues parameters p = u tan(theta/4) (scipy's from_mrp):
/// q = (1 - |p|^2, 2p) / (1 + |p|^2). Every finite p is a rotation; one with |p| > 1 is
/// taken as its shadow -p/|p|^2, the same rotation (and so never overflows: a huge p is
/// the identity it tends to).
UnitQuat mrp_to_quat(const Vec3& p);

/// The shortest modified Rodrigues parameters of q, |p| <= 1 (scipy's as_mrp): v / (1 + w)
/// of the canonical quaternion (w >= 0; at a half turn, w = 0, the first non-zero
/// component positive, so that p is one of the two of |p| = 1 always the same).
Vec3 quat_to_mrp(const UnitQuat& q);

}  // namespace orient
