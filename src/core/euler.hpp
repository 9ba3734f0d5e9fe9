// Euler angles in all 12 sequences, intrinsic and extrinsic: 24 conventions, one method.
//
// Lower-case sequences are extrinsic (fixed axes), upper-case intrinsic (moving axes), as
// scipy's Rotation.from_euler. Extrinsic "xyz" with angles (a, b, c) is
// R = Rz(c) Ry(b) Rx(a), the lecture's R(theta_x, theta_y, theta_z); intrinsic "XYZ" is
// R = Rx(a) Ry(b) Rz(c), OpenGL's glRotatef(a,x) glRotatef(b,y) glRotatef(c,z).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "core/types.hpp"

namespace orient {

struct EulerOrder {
  std::array<int, 3> axes{0, 1, 2};  // 0 = x, 1 = y, 2 = z, in the order the angles are given
  bool intrinsic = false;

  /// Proper Euler (xyx, zxz, ...) repeats its first axis; Tait-Bryan (xyz, ...) does not.
  bool proper() const { return axes[0] == axes[2]; }
  /// "xyz", "ZXZ", ...
  std::string name() const;
  bool operator==(const EulerOrder&) const = default;
};

/// "xyz" ... "ZYZ", or transforms3d's and ROS tf's axes names "sxyz" ... "rzyz" (s static
/// = lower case, r rotating = upper case: rzyx is ZYX); nullopt for anything else (mixed
/// case, repeated neighbours, ...).
std::optional<EulerOrder> parse_euler_order(std::string_view text);

/// All 24 conventions: the 12 sequences extrinsic, then the 12 intrinsic.
const std::array<EulerOrder, 24>& all_euler_orders();

/// The rotation of the three angles, given in the order of the sequence letters.
UnitQuat euler_to_quat(const EulerOrder& order, const Vec3& angles, AngleUnit unit);

struct EulerAngles {
  Vec3 angles;       // radians, in the order of the sequence letters
  bool gimbal_lock;  // the middle angle is singular; the third angle was set to 0
};

/// The terms of the direct method for the extrinsic sequence `axes` (for explain): the
/// quaternion rotated into a proper-Euler frame as (a, b, c, d), the permutation's sign,
/// and whether the sequence was Tait-Bryan. The middle angle is
/// 2 atan2(hypot(c, d), hypot(a, b)) (minus 90 degrees for Tait-Bryan), the first and
/// third atan2(b, a) -+ atan2(d, c) (the third times eps for Tait-Bryan).
struct EulerTerms {
  double a, b, c, d, eps;
  bool tait_bryan;
};
EulerTerms euler_terms(std::array<int, 3> axes, const Quat& q);

/// Angles of a unit quaternion, by the direct method of Bernardes and Viollet (2022), which
/// works for all 12 sequences with atan2 only (no asin/acos, precise everywhere).
/// Ranges: first and third in (-pi, pi]; middle in [-pi/2, pi/2] (Tait-Bryan) or [0, pi]
/// (proper Euler). Precondition: q is a unit quaternion.
EulerAngles quat_to_euler(const EulerOrder& order, const UnitQuat& q);

}  // namespace orient
