#include <catch2/catch.hpp>

#include "core/axis_angle.hpp"
#include "core/errors.hpp"
#include "support/reference.hpp"

using namespace orient;
using orient::test::kPi;

TEST_CASE("axis_angle_to_quat: the lecture's pitch, yaw and roll by +-45 degrees") {
  const double c = 0.9238795325112867, s = 0.3826834323650898;  // cos, sin 22.5
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      Vec3 u(0.0);
      u[axis] = 1;
      const Quat q = axis_angle_to_quat(u, sign * 45, AngleUnit::degrees);
      CHECK(q.w == c);
      CHECK(q[axis] == sign * s);
    }
  }
}

TEST_CASE("axis_angle_to_quat: the axis need not be unit length, zero axis and angle is identity") {
  const Quat q = axis_angle_to_quat(Vec3(0, 0, 5), 90, AngleUnit::degrees);
  CHECK(q.w == Approx(std::sqrt(0.5)));
  CHECK(q.z == Approx(std::sqrt(0.5)));
  const Quat one = axis_angle_to_quat(Vec3(0, 0, 0), 0, AngleUnit::degrees);
  CHECK(one.w == 1);
  CHECK_THROWS_AS(axis_angle_to_quat(Vec3(0, 0, 0), 10, AngleUnit::degrees), InvalidValue);
}

TEST_CASE("quat_to_axis_angle: precise near 0 degrees, where acos(w) loses half the digits") {
  const double tiny = 1e-10;
  const AxisAngle a = quat_to_axis_angle(test::from_axis(Vec3(0, 1, 0), tiny));
  CHECK(a.angle == Approx(tiny).epsilon(1e-14));
  CHECK(a.axis.y == Approx(1));
}

TEST_CASE("quat_to_axis_angle: precise near 180 degrees, angle from 0 to 180") {
  const Vec3 u = glm::normalize(Vec3(1, -2, 3));
  const AxisAngle a = quat_to_axis_angle(test::from_axis(u, kPi - 1e-9));
  CHECK(a.angle == Approx(kPi - 1e-9).epsilon(1e-15));
  CHECK(glm::length(a.axis - u) < 1e-15);
  // The long way round (-u, 2 pi - angle) comes back as the short way.
  const AxisAngle b = quat_to_axis_angle(test::from_axis(u, kPi + 0.5));
  CHECK(b.angle == Approx(kPi - 0.5));
  CHECK(b.axis.x == Approx(-u.x));
}

TEST_CASE("quat_to_axis_angle: the identity has the unit axis (1, 0, 0) and angle 0") {
  const AxisAngle a = quat_to_axis_angle(test::unit(1, 0, 0, 0));
  CHECK(a.angle == 0);
  CHECK(a.axis.x == 1);
  CHECK(quat_to_axis_angle(test::unit(-1, 0, 0, 0)).angle == 0);
}

TEST_CASE("rotvec: 90 degrees about z is (0, 0, pi/2), tiny vectors are exact, 0 is identity") {
  const Vec3 r = quat_to_rotvec(test::from_axis(Vec3(0, 0, 1), kPi / 2));
  CHECK(r.z == Approx(kPi / 2));
  CHECK(r.x == 0);
  const UnitQuat t = rotvec_to_quat(Vec3(1e-12, 0, 0));
  CHECK(t->x == Approx(5e-13).epsilon(1e-15));
  CHECK(quat_to_rotvec(t).x == Approx(1e-12).epsilon(1e-14));
  CHECK(rotvec_to_quat(Vec3(0, 0, 0))->w == 1);
}

TEST_CASE("mrp: p = u tan(theta/4), the shortest (|p| <= 1), and its shadow read as the same rotation") {
  using orient::mrp_to_quat;
  using orient::quat_to_mrp;
  const double r = std::sqrt(0.5);
  // 90 degrees about z: tan(22.5 degrees) = sqrt(2) - 1, correctly rounded 0.41421356237309503.
  const orient::Vec3 p = quat_to_mrp(orient::test::unit(r, 0, 0, r));
  CHECK(p.x == 0);
  CHECK(p.y == 0);
  CHECK(p.z == Approx(0.41421356237309503).margin(1e-16));
  // q = (1 - |p|^2, 2p) / (1 + |p|^2): p = (0, 0, 1/2) is (0.6, 0, 0, 0.8), exactly.
  const orient::Quat q = mrp_to_quat({0, 0, 0.5});
  CHECK(q.w == Approx(0.6).margin(1e-16));
  CHECK(q.z == Approx(0.8).margin(1e-16));
  // The shadow -p/|p|^2 of (0, 0, 2) is (0, 0, -1/2): the same rotation, written shortest.
  const orient::UnitQuat s = mrp_to_quat({0, 0, 2});
  CHECK(s->w == Approx(0.6).margin(1e-16));
  CHECK(s->z == Approx(-0.8).margin(1e-16));
  CHECK(quat_to_mrp(s).z == Approx(-0.5).margin(1e-16));
  // Half turn about x: |p| = 1, the canonical quaternion's (1, 0, 0) whatever the sign given.
  CHECK(quat_to_mrp(orient::test::unit(0, -1, 0, 0)).x == 1);
  CHECK(quat_to_mrp(orient::test::unit(-1, 0, 0, 0)) == orient::Vec3(0, 0, 0));  // the identity
  // A huge p tends to a full turn: the identity, never an overflow.
  const orient::Quat huge = mrp_to_quat({1e300, 1e300, 0});
  CHECK(std::abs(huge.w) == Approx(1).margin(1e-15));
}
