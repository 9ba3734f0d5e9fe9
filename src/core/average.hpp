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
/// With a translation t_i, also the weighted mean of the translations (a pose's mean).
/// Weights are held relative to the largest so far, so any finite weights (1e308) work.
class QuatMean {
 public:
  /// Precondition: weight finite and >= 0.
  void add(const UnitQuat& q, double weight = 1, const Vec3& t = Vec3(0.0));
  bool empty() const { return total_ == 0; }
  /// The mean, with w >= 0. Precondition: !empty().
  UnitQuat mean() const;
  /// sum w_i t_i / sum w_i. Precondition: !empty().
  Vec3 translation() const { return t_ / total_; }
  /// How well the mean is determined: the gap between the two largest eigenvalues over
  /// the total weight (0: two rotations are equally the mean, e.g. two 180 degrees apart).
  double definiteness() const;

 private:
  double m_[4][4] = {};
  Vec3 t_{0.0};
  double total_ = 0;  // (m_, t_ and total_ in units of scale_)
  double scale_ = 0;  // the largest weight so far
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
  UnitQuat rotation() const;
  bool unique() const;
  /// sqrt(sum w |b - R a|^2 / sum w) for rotation R, exactly as from the pairs: the sum
  /// is tr(R^T R A) + sum w |b|^2 - 2 tr(R S) with A = sum w a a^T and S = sum w a b^T, all
  /// held in double-double (about 106 bits), so that the cancellation of the terms, which
  /// are about |a|^2 when the residual is tiny, loses nothing a double would show: exact
  /// pairs give their rounding (1e-16), not 1e-8. Constant memory, one pass.
  double rms(const UnitQuat& r) const;

  /// A double-double, hi + lo (exact sums and products of doubles).
  struct Wide {
    double hi = 0, lo = 0;
  };

 private:
  double s_[3][3] = {};     // sum w a b^T
  double aa_ = 0, bb_ = 0;  // sum w |a|^2, sum w |b|^2
  Wide wa_[3][3], ws_[3][3], wbb_;  // A, S and sum w |b|^2 in double-double, for rms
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
  UnitQuat rotation();

 private:
  std::uint64_t state_;
};

}  // namespace orient
