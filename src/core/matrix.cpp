#include "core/matrix.hpp"

#include <cmath>

#include "core/constants.hpp"

namespace orient {

Mat3 quat_to_mat(const UnitQuat& q) {
  const double w = q->w, x = q->x, y = q->y, z = q->z;
  // The lecture's 2 is 2/|q|^2 for a unit q. Dividing by the computed |q|^2 gives the
  // matrix of the rotation q stands for, exactly: (sqrt 1/2, 0, 0, sqrt 1/2) rounded has
  // |q|^2 = 1 + 2e-16, and the plain formula would write 1 - 2z^2 = -2.2e-16, not 0.
  const double s = 2 / (w * w + x * x + y * y + z * z);
  Mat3 m;
  element(m, 0, 0) = 1 - s * (y * y + z * z);
  element(m, 0, 1) = s * (x * y - w * z);
  element(m, 0, 2) = s * (x * z + w * y);
  element(m, 1, 0) = s * (x * y + w * z);
  element(m, 1, 1) = 1 - s * (x * x + z * z);
  element(m, 1, 2) = s * (y * z - w * x);
  element(m, 2, 0) = s * (x * z - w * y);
  element(m, 2, 1) = s * (y * z + w * x);
  element(m, 2, 2) = 1 - s * (x * x + y * y);
  return m;
}

Quat mat_to_quat(const Mat3& m) {
  auto at = [&m](int r, int c) { return element(m, r, c); };
  const double trace = at(0, 0) + at(1, 1) + at(2, 2);
  // w -> 0 near 180 degrees, where the lecture's x = (m32 - m23)/4w divides by almost
  // zero: use whichever of w, x, y, z is largest instead.
  if (trace >= at(0, 0) && trace >= at(1, 1) && trace >= at(2, 2)) {
    const double w = 0.5 * std::sqrt(1 + trace);
    const double f = 0.25 / w;
    return {w, (at(2, 1) - at(1, 2)) * f, (at(0, 2) - at(2, 0)) * f, (at(1, 0) - at(0, 1)) * f};
  }
  if (at(0, 0) >= at(1, 1) && at(0, 0) >= at(2, 2)) {
    const double x = 0.5 * std::sqrt(1 + at(0, 0) - at(1, 1) - at(2, 2));
    const double f = 0.25 / x;
    return {(at(2, 1) - at(1, 2)) * f, x, (at(0, 1) + at(1, 0)) * f, (at(0, 2) + at(2, 0)) * f};
  }
  if (at(1, 1) >= at(2, 2)) {
    const double y = 0.5 * std::sqrt(1 - at(0, 0) + at(1, 1) - at(2, 2));
    const double f = 0.25 / y;
    return {(at(0, 2) - at(2, 0)) * f, (at(0, 1) + at(1, 0)) * f, y, (at(1, 2) + at(2, 1)) * f};
  }
  const double z = 0.5 * std::sqrt(1 - at(0, 0) - at(1, 1) + at(2, 2));
  const double f = 0.25 / z;
  return {(at(1, 0) - at(0, 1)) * f, (at(0, 2) + at(2, 0)) * f, (at(1, 2) + at(2, 1)) * f, z};
}

double orthogonality_error(const Mat3& m) {
  const Mat3 g = glm::transpose(m) * m;
  double worst = 0;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      worst = std::fmax(worst, std::abs(element(g, r, c) - (r == c ? 1.0 : 0.0)));
    }
  }
  return worst;
}

Mat3 nearest_rotation(const Mat3& m) {
  constexpr int kMaxSteps = 50;
  Mat3 x = m;
  // Quadratic convergence: from 0.1 off orthogonal, under 10 steps reach double precision.
  for (int step = 0; step < kMaxSteps; ++step) {
    const Mat3 next = 0.5 * (x + glm::transpose(glm::inverse(x)));
    double change = 0;
    for (int c = 0; c < 3; ++c) change = std::fmax(change, glm::length(next[c] - x[c]));
    x = next;
    if (change <= kPolarConverged) break;
  }
  return x;
}

}  // namespace orient
