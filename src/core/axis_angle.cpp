#include "core/axis_angle.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "core/quaternion.hpp"

namespace orient {

Quat axis_angle_to_quat(const Vec3& axis, double angle, AngleUnit unit) {
  const double n = length(axis);
  if (n == 0) {
    if (angle == 0) return {1, 0, 0, 0};
    throw InvalidValue("zero rotation axis with a non-zero angle", 0);
  }
  const SinCos h = sincos(angle / 2, unit);
  const Vec3 v = h.sin * (axis / n);  // axis / n first: 1 / n may overflow for a tiny axis
  return {h.cos, v.x, v.y, v.z};
}

AxisAngle quat_to_axis_angle(const Quat& q) {
  const Quat c = canonical(q);
  const Vec3 u(c.x, c.y, c.z);
  const double s = glm::length(u);
  if (s == 0) return {Vec3(1, 0, 0), 0};
  return {u / s, 2 * std::atan2(s, c.w)};
}

Quat rotvec_to_quat(const Vec3& r) {
  return axis_angle_to_quat(r, length(r), AngleUnit::radians);
}

Vec3 quat_to_rotvec(const Quat& q) {
  const AxisAngle a = quat_to_axis_angle(q);
  return a.angle * a.axis;
}

}  // namespace orient
