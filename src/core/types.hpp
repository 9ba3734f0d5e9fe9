// The value types of orient, in double precision.
//
// GLM's dquat(w, x, y, z) constructor is scalar first but the storage order is
// x, y, z, w: never memcpy a quaternion, always name its components.
// GLM's dmat3 is column-major: m[col][row]. Use element() to speak the lecture's m_ij.
#pragma once

#include <cassert>
#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/constants.hpp"

namespace orient {

using Quat = glm::dquat;
using Vec3 = glm::dvec3;
using Mat3 = glm::dmat3;

/// A rotation: a quaternion of unit length to rounding (| |q|^2 - 1 | < kUnitAssumed), the
/// invariant carried by the type as Sophus's SO3 carries it. Made by the functions that
/// establish it (normalize, renormalize, the conversions from every representation, the
/// product and conjugate of rotations, slerp), and by `assume` where a caller's closed form
/// gives unit length; debug builds check it there. Reads as the const Quat it holds (q->w,
/// or passed where a Quat is taken); there is no way to change it in place.
class UnitQuat {
 public:
  /// The identity.
  UnitQuat() = default;
  /// q, which the caller vouches is unit to rounding (checked in debug builds).
  static UnitQuat assume(const Quat& q) {
    assert(std::abs(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z - 1) < kUnitAssumed);
    return UnitQuat(q);
  }
  // (A copy, and quat() of a temporary too: `const Quat& q = f();` then extends the
  // copy's life and never dangles.)
  operator Quat() const { return q_; }
  const Quat& quat() const& { return q_; }
  Quat quat() const&& { return q_; }
  const Quat* operator->() const { return &q_; }
  /// -q, the same rotation.
  friend UnitQuat operator-(const UnitQuat& q) { return UnitQuat(-q.q_); }

 private:
  explicit UnitQuat(const Quat& q) : q_(q) {}
  Quat q_{1, 0, 0, 0};
};

enum class AngleUnit { radians, degrees };

/// What a written value is measured against when it is printed: without --exact, a value
/// within kCleanTolerance of its scale of a short decimal is printed as that decimal
/// (io::Cleaner). `fixed`: `size` (1 for a unit quaternion's components, a matrix's
/// entries, an axis; a half turn for angles, pi for a rotation vector). `vector`: the length of
/// the vector that the `vector` entries among one rotation's values make (a translation,
/// a rotated point). `own`: the value's magnitude (a quantity of unknown scale, such as
/// interp --lerp's fields). `exact`: printed as it is (times, flags).
/// `half_open`: a fixed-scale angle written in (-size, size] (Euler angles): cleaned to
/// -size it is written +size, the same angle (-179.99999999999997 is 180, not -180).
struct Scale {
  enum class Kind { exact, fixed, vector, own };
  Kind kind = Kind::exact;
  double size = 0;
  bool half_open = false;
};

/// The lecture's m_ij, 0-based: row i, column j.
inline double element(const Mat3& m, int row, int col) {
  return m[col][row];
}
inline double& element(Mat3& m, int row, int col) {
  return m[col][row];
}

}  // namespace orient
