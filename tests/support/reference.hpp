// Reference values built independently of the code under test: the lecture's standard
// matrices multiplied out, and comparisons of rotations up to q == -q.
#pragma once

#include <cmath>
#include <random>

#include "core/constants.hpp"
#include "core/euler.hpp"
#include "core/types.hpp"

namespace orient::test {

using ::orient::kPi;  // pi (the same constant: only one may be visible to the tests)
/// Exact up to rounding: four units in the last place of a number near 1.
inline constexpr double kFewUlps = 4 * 1.1102230246251565e-16;

/// The lecture's standard matrices Rx, Ry, Rz (column vectors), angle in radians.
inline Mat3 elementary(int axis, double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m(1.0);
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  element(m, i, i) = c;
  element(m, i, j) = -s;
  element(m, j, i) = s;
  element(m, j, j) = c;
  return m;
}

/// The definition of the 24 conventions (scipy's): extrinsic abc (t1, t2, t3) is
/// R_c(t3) R_b(t2) R_a(t1); intrinsic ABC is R_a(t1) R_b(t2) R_c(t3). Radians.
inline Mat3 euler_matrix(const EulerOrder& o, const Vec3& t) {
  const Mat3 a = elementary(o.axes[0], t[0]);
  const Mat3 b = elementary(o.axes[1], t[1]);
  const Mat3 c = elementary(o.axes[2], t[2]);
  return o.intrinsic ? a * b * c : c * b * a;
}

/// Largest component difference of two quaternions taken up to sign.
inline double quat_gap(const Quat& a, const Quat& b) {
  double plus = 0, minus = 0;
  for (int n = 0; n < 4; ++n) {
    plus = std::fmax(plus, std::abs(a[n] - b[n]));
    minus = std::fmax(minus, std::abs(a[n] + b[n]));
  }
  return std::fmin(plus, minus);
}

inline double mat_gap(const Mat3& a, const Mat3& b) {
  double worst = 0;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) worst = std::fmax(worst, std::abs(a[c][r] - b[c][r]));
  }
  return worst;
}

/// Row-major 3x3 from a list, as the lecture writes matrices.
inline Mat3 rows(double m11, double m12, double m13, double m21, double m22, double m23,
                 double m31, double m32, double m33) {
  Mat3 m;
  const double v[9] = {m11, m12, m13, m21, m22, m23, m31, m32, m33};
  for (int n = 0; n < 9; ++n) element(m, n / 3, n % 3) = v[n];
  return m;
}

/// Unit quaternion from a unit axis and an angle, written out from the lecture's
/// q = (cos(theta/2), sin(theta/2) u).
inline UnitQuat from_axis(Vec3 u, double angle) {
  u = u / std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
  const double s = std::sin(angle / 2);
  return UnitQuat::assume({std::cos(angle / 2), s * u.x, s * u.y, s * u.z});
}

/// A quaternion the test writes down as unit (a closed form, a lecture value).
inline UnitQuat unit(double w, double x, double y, double z) {
  return UnitQuat::assume(Quat(w, x, y, z));
}

/// Uniformly random unit quaternions (normalised Gaussian 4-vectors), seeded.
inline UnitQuat random_quat(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    const Quat q(g(rng), g(rng), g(rng), g(rng));
    const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (n > 1e-3) return UnitQuat::assume({q.w / n, q.x / n, q.y / n, q.z / n});
  }
}

inline Vec3 random_unit(std::mt19937_64& rng) {
  const UnitQuat q = random_quat(rng);
  return glm::normalize(Vec3(q->x, q->y, q->z));
}

}  // namespace orient::test
