#include "core/pose.hpp"

#include "core/quaternion.hpp"

namespace orient {

Pose compose(const Pose& a, const Pose& b) { return {product(a.q, b.q), rotate(a.q, b.t) + a.t}; }

Pose inverse(const Pose& p) {
  const Quat c = conjugate(p.q);
  return {c, -rotate(c, p.t)};
}

Vec3 transform(const Pose& p, const Vec3& x) { return rotate(p.q, x) + p.t; }

}  // namespace orient
