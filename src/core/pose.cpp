#include "core/pose.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "core/matrix.hpp"
#include "core/quaternion.hpp"

namespace orient {

Pose compose(const Pose& a, const Pose& b) { return {product(a.q, b.q), rotate(a.q, b.t) + a.t}; }

Pose inverse(const Pose& p) {
  const UnitQuat c = conjugate(p.q);
  return {c, -rotate(c, p.t)};
}

Vec3 transform(const Pose& p, const Vec3& x) { return rotate(p.q, x) + p.t; }

namespace {

// An entry of a rotation matrix at the value it is within rounding of, when that is one
// a quarter or half turn has: 0, +-1/2, +-1.
double snapped(double e) {
  for (double c : {0.0, 0.5, -0.5, 1.0, -1.0}) {
    if (std::abs(e - c) <= kCleanTolerance) return c;
  }
  return e;
}

}  // namespace

Traced transform(const Pose& p, const Traced& x) {
  const Mat3 m = quat_to_mat(p.q);
  Traced out;
  for (int i = 0; i < 3; ++i) {
    double sum = 0, scale = 0;
    int terms = 0;
    bool exact = true;
    for (int j = 0; j < 3; ++j) {
      const double r = snapped(element(m, i, j));
      const double term = r * x.value[j];
      sum += term;
      scale += std::abs(r) * x.scale[j];
      if (r != 0 && x.value[j] != 0) {
        ++terms;
        exact = exact && std::abs(r) == 1 && x.exact[static_cast<std::size_t>(j)];
      }
    }
    if (p.t[i] != 0) ++terms;
    sum += p.t[i];
    scale += std::abs(p.t[i]);
    out.value[i] = sum;
    out.scale[i] = scale;
    // One term that is an input's value (up to sign), or the translation's alone.
    out.exact[static_cast<std::size_t>(i)] = terms == 0 || (terms == 1 && (p.t[i] != 0 || exact));
  }
  return out;
}

}  // namespace orient
