// Rigid motions: a rotation with a translation, p' = R p + t (SE(3)), as scipy's
// RigidTransform and Eigen's Isometry3d.
#pragma once

#include <array>

#include "core/types.hpp"

namespace orient {

/// The rotation q (unit) and the translation t of p' = R p + t.
struct Pose {
  UnitQuat q;
  Vec3 t{0, 0, 0};
};

/// a then... as matrices T_a T_b: (q_a q_b, R_a t_b + t_a), b applied first.
Pose compose(const Pose& a, const Pose& b);

/// T^-1 = (q*, -R^T t).
Pose inverse(const Pose& p);

/// R x + t.
Vec3 transform(const Pose& p, const Vec3& x);

/// A computed vector and what its rounding is relative to, per component: `scale`, the
/// sum of the magnitudes of the terms that made it (its arithmetic noise is a few ulps of
/// that, however large the other components), and `exact`, a copy of an input value up
/// to its sign (no noise at all). Written numbers are cleaned at that scale, and an exact
/// copy never: rotating (1e10, 1.00001, 0) by the identity gives it back as it was.
struct Traced {
  Vec3 value{0.0};
  Vec3 scale{0.0};
  std::array<bool, 3> exact{true, true, true};
  /// An input's vector: exact.
  static Traced input(const Vec3& v) { return {v, glm::abs(v), {true, true, true}}; }
};

/// R x + t for pose p, whose t is an input's (exact), traced. R is the matrix of p.q with
/// each entry that is within rounding (kCleanTolerance) of 0, +-1/2 or +-1 set to it, so
/// that quarter and half turns permute and negate exactly.
Traced transform(const Pose& p, const Traced& x);

}  // namespace orient
