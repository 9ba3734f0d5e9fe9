#include "core/interpolate.hpp"

#include <cmath>

#include "core/libm.hpp"
#include "core/quaternion.hpp"

namespace orient {

Quat slerp(const Quat& a, const Quat& b, double t) {
  // The shorter arc: b is negated only when the two are more than 90 degrees apart in 4D
  // (a . b < 0). At exactly 90 (two rotations 180 degrees apart) neither arc is shorter,
  // and the path is the one three.js, Eigen and the glTF specification take: b as given.
  // (Decided by the dot product, as the man page and explain say: the w of a^-1 b is the
  // same number rounded otherwise, a few 1e-17 off 0 either way at a tie.)
  Quat d = product(conjugate(a), b);
  if (glm::dot(a, b) < 0) d = -d;
  const Vec3 u(d.x, d.y, d.z);
  const double s = glm::length(u);
  if (s == 0) return a;
  const double half = libm::atan2(s, d.w);  // half the angle from a to b, in [0, pi/2]
  const Vec3 v = (libm::sin(t * half) / s) * u;
  return product(a, Quat(libm::cos(t * half), v.x, v.y, v.z));
}

Vec3 log_unit(const Quat& q) {
  const Vec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s == 0) return Vec3(0.0);
  return (libm::atan2(s, q.w) / s) * v;
}

Quat exp_pure(const Vec3& v) {
  const double a = glm::length(v);
  if (a == 0) return {1, 0, 0, 0};
  const Vec3 u = (libm::sin(a) / a) * v;
  return {libm::cos(a), u.x, u.y, u.z};
}

Quat squad_tangent(const Quat& prev, const Quat& q, const Quat& next, double dt_prev,
                   double dt_next) {
  const Quat inv = conjugate(q);
  const Vec3 a = log_unit(canonical(product(inv, next)));
  const Vec3 b = log_unit(canonical(product(inv, prev)));
  const Vec3 c = -(dt_next * b + dt_prev * a) / (2 * (dt_prev + dt_next));
  return product(q, exp_pure(c));
}

Quat squad(const Quat& q0, const Quat& q1, const Quat& s0, const Quat& s1, double u) {
  return slerp(slerp(q0, q1, u), slerp(s0, s1, u), 2 * u * (1 - u));
}

Quat nlerp(const Quat& a, const Quat& b, double t) {
  const double sign = glm::dot(a, b) < 0 ? -1.0 : 1.0;
  const Quat m((1 - t) * a.w + t * sign * b.w, (1 - t) * a.x + t * sign * b.x,
               (1 - t) * a.y + t * sign * b.y, (1 - t) * a.z + t * sign * b.z);
  return normalize(m);
}

}  // namespace orient
