// Keyframe tracks: a rotation (and a translation and other values) known at keyframe times,
// sampled between them by slerp, nlerp, the lecture's Euler method, squad, or held (step).
// A track is read through a window of at most four keyframes: a segment and its neighbours,
// which give squad's tangents and the translation cubic's slopes.
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "core/euler.hpp"
#include "core/frame.hpp"
#include "core/types.hpp"

namespace orient {

enum class InterpMethod { slerp, nlerp, euler, squad, step };
/// "slerp", "nlerp", "euler", "squad", "step": every method's name, in the enum's order.
std::span<const std::string_view> method_names();
std::optional<InterpMethod> parse_method(std::string_view name);

struct Keyframe {
  double t = 0;  // (relative to the track's first keyframe: differences of them are accurate)
  UnitQuat given;    // as decoded, for output at the keyframe itself
  UnitQuat aligned;  // sign chosen for the shorter arc from the previous keyframe
  Vec3 angles;   // Euler angles in sequence order, in the track's unit: as given, or of q
  Vec3 pos;      // a pose's translation (reference frame); else 0
  std::vector<double> extra;  // other values carried along (interp --lerp)
};

/// One segment of a track, from window[i] to window[i + 1], with what its samples share:
/// squad's control points at both ends (each keyframe itself when it has no neighbour).
/// Precondition: the window's times strictly increase; its keyframes are aligned.
class Segment {
 public:
  /// `frame`: the keyframes' Euler angles are in it (the rotations are in the reference
  /// frame, core/frame), for --method euler's rotations; nullptr: the reference frame.
  Segment(std::span<const Keyframe> window, std::size_t i, InterpMethod method, const EulerOrder& order, AngleUnit unit,
          const Frame* frame = nullptr);

  const Keyframe& a() const { return w_[i_]; }
  const Keyframe& b() const { return w_[i_ + 1]; }

  /// The samples are at u, the segment's fraction: 0 at a(), 1 at b(), beyond them to
  /// extrapolate. (The caller computes u from the exact times: (t - a) / (b - a).)
  /// The rotation at u.
  UnitQuat rotation(double u) const;
  /// The translation at u: linear, or for squad a cubic Hermite whose tangent at each
  /// keyframe is the slope of the parabola through it and its neighbours (uneven spacing
  /// allowed), shared by the two segments that meet there: C1 through the keyframes; at
  /// an end, the chord's slope. Step holds it (until u = 1).
  Vec3 position(double u) const;
  /// Each of the other values at u, along the same curves as the translation.
  void extras(double u, std::vector<double>& out) const;
  /// The Euler angles themselves (the track's unit) for the methods that write them so:
  /// --method euler's are the interpolated angles (190 to 350 passes 270), step's the held
  /// keyframe's; nullopt for the others, whose angles come from the rotation.
  std::optional<Vec3> angles(double u) const;

 private:
  template <class T, class Get>
  T curve(double u, Get get) const;

  std::span<const Keyframe> w_;
  std::size_t i_;
  InterpMethod method_;
  EulerOrder order_;
  AngleUnit unit_;
  const Frame* frame_;
  UnitQuat sa_, sb_;  // squad's control points
};

}  // namespace orient
