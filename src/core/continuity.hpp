// Continuous streams of rotations (--continuous): of the values that give a rotation,
// each record gets the ones nearest the previous record's, so that curves do not jump.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/representation.hpp"

namespace orient {

/// Keeps the values written as `rep` under `conv` continuous, record after record:
/// - a quaternion is the sign, q or -q, nearest the previous one (kept as computed when
///   they are exactly 90 degrees apart in 4D);
/// - Euler angles are, of every triple that gives the rotation (each angle plus or minus
///   whole turns, and the sequence's second solution: (a + 180, 180 - b, c + 180) for
///   Tait-Bryan, (a + 180, -b, c + 180) for proper Euler), the one nearest the previous:
///   each angle moved by whole turns to within a half turn of the previous, then of the
///   two solutions the one of the smaller sum of differences, as Blender's
///   Matrix.to_euler(order, compatible) chooses. Angles may leave the usual ranges.
/// Matrices are continuous already; axis-angle and rotation vectors are left as computed.
/// For Rep::all, the quaternion and the Euler parts; for a pose, after the translation.
class Continuity {
 public:
  Continuity(Rep rep, const Convention& conv);

  /// `values`: one rotation's output values, as encode() or encode_pose() wrote them;
  /// changed in place. The first record is kept as it is.
  void apply(std::span<double> values);

 private:
  void quaternion(std::span<double> q, std::span<const double> before) const;
  void euler(std::span<double> a, std::span<const double> before) const;

  Convention conv_;
  std::ptrdiff_t quat_at_ = -1, euler_at_ = -1;  // where the parts start; -1: none
  std::vector<double> previous_;                 // the last values written
};

}  // namespace orient
