// Rotation matrices acting on column vectors, p' = M p, as in the lecture's formula.
#pragma once

#include "core/types.hpp"

namespace orient {

/// The lecture's matrix of a unit quaternion (1-2y^2-2z^2, 2xy-2wz, 2xz+2wy; ...), with
/// 2 read as 2/|q|^2 so that the rounding of q's components does not show.
/// Precondition: q is a unit quaternion to rounding (decode() guarantees it).
Mat3 quat_to_mat(const UnitQuat& q);

/// The unit quaternion of a rotation matrix by Shepperd's method: the largest of
/// 4w^2, 4x^2, 4y^2, 4z^2 (read off the trace and the diagonal) is taken by a square root
/// and the others by the symmetric and antisymmetric sums divided by it, so nothing divides
/// by a small number, at 180 degrees included. Precondition: m is a rotation
/// (orthogonal, det +1) to double precision; see nearest_rotation() otherwise.
Quat mat_to_quat(const Mat3& m);

/// max |(M^T M - I)_ij|: 0 for a rotation, about 1e-16 for one computed in doubles.
double orthogonality_error(const Mat3& m);

/// The rotation nearest to m in the Frobenius norm (the orthogonal polar factor), by
/// Newton's iteration X <- (X + X^-T) / 2. Precondition: det m > 0 and m is not far from
/// orthogonal (the iteration converges quadratically from there).
Mat3 nearest_rotation(const Mat3& m);

}  // namespace orient
