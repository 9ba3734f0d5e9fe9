// The rotation that points an object along a direction: Blender's to_track_quat, three.js's
// lookAt, Unity's LookRotation, scipy's align_vectors with the direction weighted exactly.
#pragma once

#include "core/types.hpp"

namespace orient {

/// The rotation R taking the object's `forward` axis onto dir / |dir| and its `up` axis as
/// near `up_hint` as that allows: onto the part of up_hint perpendicular to dir,
/// normalised. R = [F U S] [f u s]^T with S = F x U, s = f x u, as a quaternion by
/// Shepperd's method. When up_hint is within kLookAtParallel (relative) of parallel to dir,
/// the up axis is not determined: R is then the shortest turn from forward to dir (as
/// scipy's align_vectors gives it), a half turn about `up` when dir is -forward, and
/// `parallel` says so.
/// Preconditions: forward and up perpendicular unit vectors. Throws InvalidValue when dir
/// or up_hint is zero or not finite.
struct LookAt {
  UnitQuat q;
  bool parallel;
};
LookAt look_at(const Vec3& dir, const Vec3& up_hint, const Vec3& forward, const Vec3& up);

}  // namespace orient
