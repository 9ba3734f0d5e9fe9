#include "core/look_at.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/matrix.hpp"
#include "core/quaternion.hpp"

namespace orient {

namespace {

Vec3 unit(const Vec3& v, const char* what, int first) {
  const double n = length(v);
  if (!std::isfinite(n)) throw InvalidValue(std::string(what) + " is not finite", first);
  if (n == 0) throw InvalidValue(std::string(what) + " is zero: it has no direction", first);
  return v / n;
}

}  // namespace

LookAt look_at(const Vec3& dir, const Vec3& up_hint, const Vec3& forward, const Vec3& up) {
  const Vec3 f = unit(dir, "the direction", 0);
  const Vec3 hint = unit(up_hint, "the up vector", 3);
  Vec3 p = hint - glm::dot(hint, f) * f;
  if (length(p) <= kLookAtParallel) {
    const double c = glm::dot(forward, f);
    if (1 + c <= kLookAtParallel) return {UnitQuat::assume({0, up.x, up.y, up.z}), true};
    const Vec3 v = glm::cross(forward, f);
    return {normalize(Quat(1 + c, v.x, v.y, v.z)), true};
  }
  p = p / length(p);
  p = glm::normalize(p - glm::dot(p, f) * f);  // once more: orthogonal to rounding
  const Mat3 target(f, p, glm::cross(f, p));  // columns
  const Mat3 object(forward, up, glm::cross(forward, up));
  return {UnitQuat::assume(mat_to_quat(target * glm::transpose(object))), false};
}

}  // namespace orient
