#include "core/interpolate.hpp"

#include <cmath>

#include "core/libm.hpp"
#include "core/quaternion.hpp"

namespace orient {

UnitQuat slerp(const UnitQuat& a, const UnitQuat& b, double t) {
  // The shorter arc: b is negated only when the two are more than 90 degrees apart in 4D
  // (a . b < 0). At exactly 90 (two rotations 180 degrees apart) neither arc is shorter,
  // and the path is the one three.js, Eigen and the glTF specification take: b as given.
  // (Decided by the dot product, as the man page and explain say: the w of a^-1 b is the
  // same number rounded otherwise, a few 1e-17 off 0 either way at a tie.)
  Quat d = product(conjugate(a), b);
  if (glm::dot(a.quat(), b.quat()) < 0) d = -d;
  const Vec3 u(d.x, d.y, d.z);
  const double s = glm::length(u);
  if (s == 0) return a;
  const double half = libm::atan2(s, d.w);  // half the angle from a to b, in [0, pi/2]
  const Vec3 v = (libm::sin(t * half) / s) * u;
  return product(a, UnitQuat::assume({libm::cos(t * half), v.x, v.y, v.z}));
}

Vec3 log_unit(const UnitQuat& unit) {
  const Quat& q = unit;
  const Vec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s == 0) return Vec3(0.0);
  return (libm::atan2(s, q.w) / s) * v;
}

UnitQuat exp_pure(const Vec3& v) {
  const double a = glm::length(v);
  if (a == 0) return UnitQuat();
  const Vec3 u = (libm::sin(a) / a) * v;
  return UnitQuat::assume({libm::cos(a), u.x, u.y, u.z});
}

UnitQuat squad_tangent(const UnitQuat& prev, const UnitQuat& q, const UnitQuat& next, double dt_prev,
                   double dt_next) {
  const UnitQuat inv = conjugate(q);
  const Vec3 a = log_unit(canonical(product(inv, next)));
  const Vec3 b = log_unit(canonical(product(inv, prev)));
  const Vec3 c = -(dt_next * b + dt_prev * a) / (2 * (dt_prev + dt_next));
  return product(q, exp_pure(c));
}

UnitQuat squad(const UnitQuat& q0, const UnitQuat& q1, const UnitQuat& s0, const UnitQuat& s1, double u) {
  return slerp(slerp(q0, q1, u), slerp(s0, s1, u), 2 * u * (1 - u));
}

UnitQuat nlerp(const UnitQuat& ua, const UnitQuat& ub, double t) {
  const Quat& a = ua;
  const Quat& b = ub;
  const double sign = glm::dot(a, b) < 0 ? -1.0 : 1.0;
  const Quat m((1 - t) * a.w + t * sign * b.w, (1 - t) * a.x + t * sign * b.x,
               (1 - t) * a.y + t * sign * b.y, (1 - t) * a.z + t * sign * b.z);
  return normalize(m);
}

}  // namespace orient
