#include "core/interpolate.hpp"

#include <cmath>

#include "core/quaternion.hpp"

namespace orient {

Quat slerp(const Quat& a, const Quat& b, double t) {
  const Quat d = canonical(product(conjugate(a), b));  // w >= 0: the shorter arc
  const Vec3 u(d.x, d.y, d.z);
  const double s = glm::length(u);
  if (s == 0) return a;
  const double half = std::atan2(s, d.w);  // half the angle from a to b, in [0, pi/2]
  const Vec3 v = (std::sin(t * half) / s) * u;
  return product(a, Quat(std::cos(t * half), v.x, v.y, v.z));
}

Quat nlerp(const Quat& a, const Quat& b, double t) {
  const double sign = glm::dot(a, b) < 0 ? -1.0 : 1.0;
  const Quat m((1 - t) * a.w + t * sign * b.w, (1 - t) * a.x + t * sign * b.x,
               (1 - t) * a.y + t * sign * b.y, (1 - t) * a.z + t * sign * b.z);
  return normalize(m);
}

}  // namespace orient
