// The value types of orient, in double precision.
//
// GLM's dquat(w, x, y, z) constructor is scalar first but the storage order is
// x, y, z, w: never memcpy a quaternion, always name its components.
// GLM's dmat3 is column-major: m[col][row]. Use element() to speak the lecture's m_ij.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace orient {

using Quat = glm::dquat;
using Vec3 = glm::dvec3;
using Mat3 = glm::dmat3;

enum class AngleUnit { radians, degrees };

/// The lecture's m_ij, 0-based: row i, column j.
inline double element(const Mat3& m, int row, int col) {
  return m[col][row];
}
inline double& element(Mat3& m, int row, int col) {
  return m[col][row];
}

}  // namespace orient
