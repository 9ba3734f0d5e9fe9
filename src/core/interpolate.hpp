// Interpolation between two rotations along the shorter arc (q and -q are one rotation).
#pragma once

#include "core/types.hpp"

namespace orient {

/// Constant angular velocity from a (t = 0) to b (t = 1): a (a^-1 b)^t, computed from the
/// half-angle by atan2 so that nearly equal rotations interpolate exactly (no division by
/// sin of a tiny angle). Precondition: a and b are unit quaternions.
Quat slerp(const Quat& a, const Quat& b, double t);

/// normalize((1 - t) a + t b), b's sign chosen for the shorter arc. Cheaper than slerp;
/// its angular velocity is not constant. Precondition: a and b are unit quaternions.
Quat nlerp(const Quat& a, const Quat& b, double t);

}  // namespace orient
