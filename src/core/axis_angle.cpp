#include "core/axis_angle.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "core/libm.hpp"
#include "core/quaternion.hpp"

namespace orient {

namespace {

// axis / |axis|, scaled by its largest component first when |axis| is beyond the doubles
// (components near DBL_MAX). Precondition: axis is finite and non-zero.
Vec3 unit(const Vec3& axis, double n) {
  if (std::isfinite(n)) return axis / n;  // (axis / n, not axis * (1 / n): 1 / n may overflow)
  const Vec3 s = axis / std::fmax(std::fmax(std::abs(axis.x), std::abs(axis.y)), std::abs(axis.z));
  return s / length(s);
}

}  // namespace

UnitQuat axis_angle_to_quat(const Vec3& axis, double angle, AngleUnit unit_of_angle) {
  const double n = length(axis);
  if (n == 0) {
    if (angle == 0) return UnitQuat();
    throw InvalidValue("zero rotation axis with a non-zero angle", 0);
  }
  const SinCos h = sincos(angle / 2, unit_of_angle);
  const Vec3 v = h.sin * unit(axis, n);
  return UnitQuat::assume({h.cos, v.x, v.y, v.z});
}

AxisAngle quat_to_axis_angle(const UnitQuat& q) {
  const Quat c = canonical(q.quat());
  const Vec3 u(c.x, c.y, c.z);
  const double s = glm::length(u);
  if (s == 0) return {Vec3(1, 0, 0), 0};
  return {u / s, 2 * libm::atan2(s, c.w)};
}

UnitQuat rotvec_to_quat(const Vec3& r) {
  const double angle = length(r);
  if (!std::isfinite(angle)) {  // (|r| of components near DBL_MAX: no double holds the angle)
    throw InvalidValue("a rotation vector whose angle |r| is beyond the range of a double");
  }
  return axis_angle_to_quat(r, angle, AngleUnit::radians);
}

Vec3 quat_to_rotvec(const UnitQuat& q) {
  const AxisAngle a = quat_to_axis_angle(q);
  return a.angle * a.axis;
}

UnitQuat mrp_to_quat(const Vec3& p) {
  Vec3 s = p;
  double n2 = dot(s, s);
  if (n2 > 1) {  // the shadow, the same rotation, |s| < 1 (p/inf: the identity)
    s = -p / n2;
    n2 = dot(s, s);
  }
  const double d = 1 + n2;
  return renormalize(Quat((1 - n2) / d, 2 * s.x / d, 2 * s.y / d, 2 * s.z / d));
}

Vec3 quat_to_mrp(const UnitQuat& q) {
  const Quat c = canonical(q.quat());
  return Vec3(c.x, c.y, c.z) / (1 + c.w);
}

}  // namespace orient
