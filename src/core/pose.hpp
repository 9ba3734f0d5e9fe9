// Rigid motions: a rotation with a translation, p' = R p + t (SE(3)), as scipy's
// RigidTransform and Eigen's Isometry3d.
#pragma once

#include "core/types.hpp"

namespace orient {

/// The rotation q (unit) and the translation t of p' = R p + t.
struct Pose {
  Quat q;
  Vec3 t{0, 0, 0};
};

/// a then... as matrices T_a T_b: (q_a q_b, R_a t_b + t_a), b applied first.
Pose compose(const Pose& a, const Pose& b);

/// T^-1 = (q*, -R^T t).
Pose inverse(const Pose& p);

/// R x + t.
Vec3 transform(const Pose& p, const Vec3& x);

}  // namespace orient
