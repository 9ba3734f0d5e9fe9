// Coordinate frames: where +x, +y and +z point, and rotations re-expressed between frames,
// handedness included: R' = B R B^T and p' = B p for the signed permutation B.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/types.hpp"

namespace orient {

/// A frame named by where its axes point, one letter each: of R/L (right, left), U/D
/// (up, down), F/B (forward, back), as an asset sees itself (its right, its up, the way its
/// front faces) — LUF a glTF, three.js or Godot asset, RUB their cameras (and OpenGL's),
/// RUF Unity's, FRU Unreal's, LBU a Blender asset (facing -y), RDF OpenCV's camera, FLU a
/// ROS body, FRD an aircraft's — or of E/W, N/S, U/D for world frames (ENU, NED), read as
/// a viewer facing north sees them (east right, north ahead).
struct Frame {
  std::string code;
  Mat3 to_reference;  // M: coordinates in this frame -> in the reference RFU frame
  Mat3 proper;        // det(M) M, a rotation: M R M^T = P R P^T
};

/// "FLU", "ned", ...: the frame, or nullopt when the code is not three letters of one
/// family naming three different axes.
std::optional<Frame> parse_frame(std::string_view code);

/// The frames of the tools orient knows (LUF glTF, RUB a camera, RUF Unity, FRU Unreal, LBU
/// Blender, RDF OpenCV, FLU ROS, FRD and NED aircraft, ENU ROS's world...): what
/// completions and help offer.
std::span<const std::string_view> named_frames();

/// Rotation q, given in this frame, in the reference frame: M R M^T, which for the
/// quaternion (w, v) is (w, P v), exact (P permutes and negates).
UnitQuat to_reference(const Frame& f, const UnitQuat& q);

/// Rotation q, given in the reference frame, in this frame: M^T R M, (w, P^T v).
UnitQuat from_reference(const Frame& f, const UnitQuat& q);

/// Rotation q, given in frame `from`, in frame `to`: B R B^T with B = M_to^T M_from.
UnitQuat change_frame(const UnitQuat& q, const Frame& from, const Frame& to);

/// Point p, given in frame `from`, in frame `to` (B p).
Vec3 change_frame(const Vec3& p, const Frame& from, const Frame& to);

}  // namespace orient
