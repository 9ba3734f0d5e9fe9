#include <catch2/catch.hpp>

#include "core/matrix.hpp"
#include "support/reference.hpp"

using namespace orient;
using orient::test::kPi;

TEST_CASE("quat_to_mat: 90 degrees about z is the lecture's Rz(90)") {
  const Mat3 m = quat_to_mat(test::from_axis(Vec3(0, 0, 1), kPi / 2));
  CHECK(test::mat_gap(m, test::rows(0, -1, 0, 1, 0, 0, 0, 0, 1)) < 1e-15);
}

TEST_CASE("quat_to_mat: equals the standard matrix about each axis") {
  for (int axis = 0; axis < 3; ++axis) {
    for (double a : {0.1, 1.0, 2.0, -2.5, kPi}) {
      Vec3 u(0.0);
      u[axis] = 1;
      CHECK(test::mat_gap(quat_to_mat(test::from_axis(u, a)), test::elementary(axis, a)) < 1e-15);
    }
  }
}

TEST_CASE("mat2quat: exact at 180 degrees where the trace method divides by zero") {
  // trace = -1 -> 4w^2 = 0: the lecture's x = (m32 - m23)/4w is 0/0 here.
  const Quat x = mat_to_quat(test::rows(1, 0, 0, 0, -1, 0, 0, 0, -1));
  CHECK(test::quat_gap(x, Quat(0, 1, 0, 0)) == 0);
  const Quat y = mat_to_quat(test::rows(-1, 0, 0, 0, 1, 0, 0, 0, -1));
  CHECK(test::quat_gap(y, Quat(0, 0, 1, 0)) == 0);
  const Quat z = mat_to_quat(test::rows(-1, 0, 0, 0, -1, 0, 0, 0, 1));
  CHECK(test::quat_gap(z, Quat(0, 0, 0, 1)) == 0);
  // 180 degrees about (1, 1, 0)/sqrt 2: R = 2uu^T - I = [[0,1,0],[1,0,0],[0,0,-1]].
  const Quat d = mat_to_quat(test::rows(0, 1, 0, 1, 0, 0, 0, 0, -1));
  CHECK(test::quat_gap(d, Quat(0, std::sqrt(0.5), std::sqrt(0.5), 0)) < test::kFewUlps);
}

TEST_CASE("mat2quat: every branch of Shepperd's method recovers random rotations") {
  std::mt19937_64 rng(13);
  int branch_hits[4] = {0, 0, 0, 0};
  for (int n = 0; n < 2000; ++n) {
    const Vec3 u = test::random_unit(rng);
    // Angles near 180 degrees make x, y or z the largest component.
    const double angle = n % 2 == 0 ? kPi - 1e-7 * (n % 7) : std::fmod(0.37 * n, kPi);
    const UnitQuat q = test::from_axis(u, angle);
    const Quat back = mat_to_quat(quat_to_mat(q));
    const double big = std::fmax(std::fmax(std::abs(q->w), std::abs(q->x)),
                                 std::fmax(std::abs(q->y), std::abs(q->z)));
    for (int c = 0; c < 4; ++c) branch_hits[c] += std::abs(q.quat()[c]) == big ? 1 : 0;
    CHECK(test::quat_gap(back, q) < test::kFewUlps);
  }
  for (int c = 0; c < 4; ++c) CHECK(branch_hits[c] > 0);
}

TEST_CASE("orthogonality_error: 0 for a rotation, the size of the defect otherwise") {
  CHECK(orthogonality_error(test::elementary(2, 0.5)) < 1e-15);
  // diag(1.01, 1, 1): (M^T M)_11 = 1.0201.
  CHECK(orthogonality_error(test::rows(1.01, 0, 0, 0, 1, 0, 0, 0, 1)) == Approx(0.0201));
}

TEST_CASE("nearest_rotation: a scaled or symmetrically perturbed rotation comes back") {
  const Mat3 r = test::elementary(1, 0.8);
  // The polar factor of s R (s > 0) is R; so is that of R S for S symmetric positive.
  CHECK(test::mat_gap(nearest_rotation(1.05 * r), r) < 1e-14);
  const Mat3 s = test::rows(1.02, 0.01, 0, 0.01, 0.99, 0.005, 0, 0.005, 1.0);
  CHECK(test::mat_gap(nearest_rotation(r * s), r) < 1e-14);
  CHECK(orthogonality_error(nearest_rotation(r * s)) < 1e-15);
}

TEST_CASE("nearest_rotation: the lecture's two-decimal airplane matrix becomes a rotation") {
  // The printout's matrix, in the rows as printed (see test_lecture.cpp for its meaning).
  const Mat3 printed = test::rows(0.55, 0.82, 0.06, -0.43, 0.22, 0.87, 0.71, -0.51, 0.48);
  const Mat3 r = nearest_rotation(printed);
  CHECK(orthogonality_error(r) < 1e-15);
  CHECK(glm::determinant(r) == Approx(1));
  CHECK(test::mat_gap(r, printed) < 0.03);
}
