// Interpolation between two rotations along the shorter arc (q and -q are one rotation).
#pragma once

#include "core/types.hpp"

namespace orient {

/// Constant angular velocity from a (t = 0) to b (t = 1): a (a^-1 b)^t, computed from the
/// half-angle by atan2 so that nearly equal rotations interpolate exactly (no division by
/// sin of a tiny angle), along the shorter arc: b is taken as -b when a.b < 0, and as
/// given when a.b = 0 (three.js, Eigen, glTF). Precondition: a and b are unit quaternions.
UnitQuat slerp(const UnitQuat& a, const UnitQuat& b, double t);

/// log of a unit quaternion with w >= 0: the vector (theta/2) u of q = (cos theta/2,
/// sin theta/2 u), exact near the identity. Precondition: q is unit, w >= 0.
Vec3 log_unit(const UnitQuat& q);

/// exp of the pure quaternion (0, v): (cos |v|, sin|v|/|v| v), exact near 0.
UnitQuat exp_pure(const Vec3& v);

/// The inner control point s_i of a squad spline at keyframe q with neighbours prev and
/// next, dt_prev and dt_next the times from prev to q and from q to next:
/// s_i = q exp(c), c = -(dt_next b + dt_prev a) / (2 (dt_prev + dt_next)) with
/// a = log(q^-1 next), b = log(q^-1 prev). This makes the angular velocity continuous
/// in time at q: squad leaves q with derivative q (a + 2c) per unit of its parameter, and
/// arrives with q (-b - 2c); over segments of lengths dt_next and dt_prev the velocities
/// are (a + 2c)/dt_next and -(b + 2c)/dt_prev, equal for this c. Even spacing gives
/// Shoemake's c = -(a + b)/4. Precondition: unit quaternions in one hemisphere (each
/// neighbour's sign chosen for the shorter arc), dt_prev and dt_next > 0.
UnitQuat squad_tangent(const UnitQuat& prev, const UnitQuat& q, const UnitQuat& next, double dt_prev,
                   double dt_next);

/// Shoemake's squad on one segment: slerp(slerp(q0, q1, u), slerp(s0, s1, u), 2u(1 - u)),
/// through q0 at u = 0 and q1 at u = 1. Precondition: unit quaternions, q1 on q0's side.
UnitQuat squad(const UnitQuat& q0, const UnitQuat& q1, const UnitQuat& s0, const UnitQuat& s1, double u);

/// normalize((1 - t) a + t b), b's sign chosen for the shorter arc. Cheaper than slerp;
/// its angular velocity is not constant. Precondition: a and b are unit quaternions.
UnitQuat nlerp(const UnitQuat& a, const UnitQuat& b, double t);

}  // namespace orient
