#include "core/quaternion.hpp"

#include <array>
#include <cmath>
#include <string>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/libm.hpp"

namespace orient {

namespace {

Vec3 vec(const Quat& q) {
  return {q.x, q.y, q.z};
}

// Only the all-zero quaternion has no direction: 1e-200 (1, 0, 0, 0) is the identity.
void require_nonzero(double n) {
  if (!(n > 0)) throw InvalidValue("zero quaternion: it has no direction");
}

// sqrt(sum of a[k]^2) without overflow or underflow in the squares (components past
// 1.3e154 square to infinity; below 1.5e-154 to nothing): the plain sum when it is within
// kSafeSquares, else the sum of squares of a / max |a|, scaled back.
template <std::size_t N>
double safe_length(const std::array<double, N>& a) {
  double n2 = 0;
  for (double c : a) n2 += c * c;
  if (n2 >= kSafeSquares.min && n2 <= kSafeSquares.max) return std::sqrt(n2);
  double big = 0;
  for (double c : a) big = std::fmax(big, std::abs(c));
  if (big == 0 || !std::isfinite(big)) return big;
  double scaled = 0;
  for (double c : a) scaled += (c / big) * (c / big);
  return big * std::sqrt(scaled);
}

}  // namespace

Quat product(const Quat& a, const Quat& b) {
  const Vec3 u1 = vec(a);
  const Vec3 u2 = vec(b);
  const Vec3 u = a.w * u2 + b.w * u1 + glm::cross(u1, u2);
  return {a.w * b.w - glm::dot(u1, u2), u.x, u.y, u.z};
}

UnitQuat product(const UnitQuat& a, const UnitQuat& b) {
  return UnitQuat::assume(product(a.quat(), b.quat()));
}

Quat conjugate(const Quat& q) {
  return {q.w, -q.x, -q.y, -q.z};
}

UnitQuat conjugate(const UnitQuat& q) {
  return UnitQuat::assume(conjugate(q.quat()));
}

double norm(const Quat& q) {
  return safe_length(std::array{q.w, q.x, q.y, q.z});
}

double length(const Vec3& v) {
  return safe_length(std::array{v.x, v.y, v.z});
}

Quat inverse(const Quat& q) {
  // qbar / |q| / |q|: |q|^2 itself would overflow or underflow where |q| does not.
  const double n = norm(q);
  require_nonzero(n);
  const Quat c = conjugate(q);
  return {c.w / n / n, c.x / n / n, c.y / n / n, c.z / n / n};
}

UnitQuat inverse(const UnitQuat& q) {
  return UnitQuat::assume(inverse(q.quat()));
}

UnitQuat normalize(const Quat& q) {
  const double n = norm(q);
  require_nonzero(n);
  if (std::isfinite(n)) return UnitQuat::assume({q.w / n, q.x / n, q.y / n, q.z / n});
  // |q| beyond the doubles (components near DBL_MAX): scaled by the largest first.
  const double big = std::fmax(std::fmax(std::abs(q.w), std::abs(q.x)), std::fmax(std::abs(q.y), std::abs(q.z)));
  const Quat s{q.w / big, q.x / big, q.y / big, q.z / big};
  const double m = norm(s);
  return UnitQuat::assume({s.w / m, s.x / m, s.y / m, s.z / m});
}

Quat canonical(const Quat& q) {
  bool flip = q.w < 0;
  if (q.w == 0) {
    const double first = q.x != 0 ? q.x : (q.y != 0 ? q.y : q.z);
    flip = first < 0;
  }
  // Adding 0.0 turns any -0 into +0.
  return flip ? Quat(-q.w + 0.0, -q.x + 0.0, -q.y + 0.0, -q.z + 0.0)
              : Quat(q.w + 0.0, q.x + 0.0, q.y + 0.0, q.z + 0.0);
}

UnitQuat canonical(const UnitQuat& q) {
  return UnitQuat::assume(canonical(q.quat()));
}

UnitQuat axis_rotation(int axis, double angle, AngleUnit unit) {
  const SinCos h = sincos(angle / 2, unit);
  Quat q(h.cos, 0, 0, 0);
  q[axis] = h.sin;  // GLM's operator[] indexes x, y, z, w in storage order.
  return UnitQuat::assume(q);
}

Vec3 rotate(const UnitQuat& unit, const Vec3& v) {
  const Quat& q = unit;
  const Vec3 u = vec(q);
  const double s = q.w;
  // q^-1 = qbar / |q|^2: dividing by the computed |q|^2 keeps a rounded unit quaternion
  // from scaling the point by 1 + 2e-16.
  const double n2 = s * s + glm::dot(u, u);
  return ((s * s - glm::dot(u, u)) * v + 2.0 * glm::dot(u, v) * u + 2.0 * s * glm::cross(u, v)) /
         n2;
}

double angle_between(const UnitQuat& a, const UnitQuat& b) {
  const Quat d = product(conjugate(a), b);
  // atan2 of the half-angle's sine and cosine: exact near 0 and near 180, unlike acos.
  return 2.0 * libm::atan2(glm::length(vec(d)), std::abs(d.w));
}

SwingTwist swing_twist(const UnitQuat& q_in, const Vec3& axis) {
  const UnitQuat q = q_in->w < 0 ? UnitQuat::assume(-q_in.quat()) : q_in;
  const double along = q->x * axis.x + q->y * axis.y + q->z * axis.z;
  const double t = libm::hypot(q->w, along);
  if (t < kSwingTwistSingular) return {q, UnitQuat(), 0, true};
  const double s = along / t;
  const UnitQuat twist = UnitQuat::assume({q->w / t, s * axis.x, s * axis.y, s * axis.z});
  return {product(q, conjugate(twist)), twist, 2 * libm::atan2(along, q->w), false};
}

}  // namespace orient
