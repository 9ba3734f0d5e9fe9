// Rotations from many: the mean of a stream of rotations, the rotation that aligns one set
// of vectors with another, and uniformly random rotations. Mean and align are both the
// largest eigenvector of a symmetric 4x4 matrix (Markley et al. 2007; Horn 1987), found by
// one Jacobi solver.
#pragma once

#include <cstdint>

#include "core/types.hpp"

namespace orient {

/// The eigenvalues (descending) and unit eigenvectors (columns, w x y z) of a symmetric
/// 4x4 matrix, by cyclic Jacobi rotations (exact to rounding; at most 50 sweeps).
struct Eigen4 {
  double values[4];
  double vectors[4][4];  // vectors[k][c]: component k of the eigenvector of values[c]
};
Eigen4 symmetric_eigen(const double m[4][4]);

/// Markley's quaternion average: the rotation whose quaternion maximises sum w_i (q . q_i)^2,
/// the largest eigenvector of M = sum w_i q_i q_i^T. Constant memory: M is the state. The
/// sign of each q_i does not matter (q q^T = (-q)(-q)^T). As scipy's Rotation.mean.
class QuatMean {
 public:
  void add(const Quat& q, double weight = 1);
  bool empty() const { return total_ == 0; }
  /// The mean, with w >= 0. Precondition: !empty().
  Quat mean() const;
  /// How well the mean is determined: the gap between the two largest eigenvalues over
  /// the total weight (0: two rotations are equally the mean, e.g. two 180 degrees apart).
  double definiteness() const;

 private:
  double m_[4][4] = {};
  double total_ = 0;
};

/// Horn's closed form of the rotation R minimising sum w_i |b_i - R a_i|^2 (Kabsch): the
/// largest eigenvector of a 4x4 matrix of the cross-covariance sum w_i a_i b_i^T. As
/// scipy's Rotation.align_vectors(b, a).
class VectorAlign {
 public:
  void add(const Vec3& a, const Vec3& b, double weight = 1);
  bool empty() const { return pairs_ == 0; }
  /// The rotation; for fewer than two independent pairs (unique() false), the smallest
  /// rotation taking the first a to the first b (three.js's setFromUnitVectors).
  Quat rotation() const;
  bool unique() const;
  /// sqrt(sum w |b - R a|^2 / sum w) for rotation R.
  double rms(const Quat& r) const;

 private:
  double s_[3][3] = {};     // sum w a b^T
  double aa_ = 0, bb_ = 0;  // sum w |a|^2, sum w |b|^2
  double total_ = 0;
  std::size_t pairs_ = 0;
  Vec3 first_a_{0.0}, first_b_{0.0};
};

/// A reproducible generator: splitmix64, the same numbers on every machine for a seed.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  /// Uniform in [0, 1), 53 bits.
  double uniform();
  /// A rotation uniformly distributed over SO(3) (Shoemake 1992), w >= 0.
  Quat rotation();

 private:
  std::uint64_t state_;
};

}  // namespace orient
