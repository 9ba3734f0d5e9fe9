#include <catch2/catch.hpp>

#include "core/interpolate.hpp"
#include "core/quaternion.hpp"
#include "support/reference.hpp"

using namespace orient;
using orient::test::kPi;

TEST_CASE("slerp: halfway from identity to 90 degrees about z is 45 degrees about z") {
  const Quat a(1, 0, 0, 0), b = test::from_axis(Vec3(0, 0, 1), kPi / 2);
  CHECK(test::quat_gap(slerp(a, b, 0.5), test::from_axis(Vec3(0, 0, 1), kPi / 4)) < test::kFewUlps);
  CHECK(test::quat_gap(slerp(a, b, 0.25), test::from_axis(Vec3(0, 0, 1), kPi / 8)) < test::kFewUlps);
}

TEST_CASE("slerp: endpoints are the keyframes") {
  std::mt19937_64 rng(17);
  for (int n = 0; n < 50; ++n) {
    const Quat a = test::random_quat(rng), b = test::random_quat(rng);
    CHECK(test::quat_gap(slerp(a, b, 0), a) < 1e-15);
    CHECK(test::quat_gap(slerp(a, b, 1), b) < 1e-15);
  }
}

TEST_CASE("slerp: shortest arc, the same for b and -b") {
  const Quat a(1, 0, 0, 0), b = test::from_axis(Vec3(1, 0, 0), 3.0);
  const Quat m1 = slerp(a, b, 0.5), m2 = slerp(a, -b, 0.5);
  CHECK(test::quat_gap(m1, m2) < test::kFewUlps);
  CHECK(angle_between(a, m1) == Approx(1.5));
}

TEST_CASE("slerp: exact for nearly equal rotations") {
  const Quat a = test::from_axis(Vec3(0, 1, 0), 0.3);
  const Quat b = test::from_axis(Vec3(0, 1, 0), 0.3 + 1e-12);
  CHECK(test::quat_gap(slerp(a, b, 0.5), test::from_axis(Vec3(0, 1, 0), 0.3 + 5e-13)) < test::kFewUlps);
}

TEST_CASE("nlerp: normalised, shortest arc, endpoints, and the same midpoint as slerp") {
  const Quat a(1, 0, 0, 0), b = test::from_axis(Vec3(0, 0, 1), kPi / 2);
  // The midpoint of a symmetric pair lies on the same great circle halfway.
  CHECK(test::quat_gap(nlerp(a, b, 0.5), slerp(a, b, 0.5)) < 1e-15);
  CHECK(test::quat_gap(nlerp(a, -b, 0.5), slerp(a, b, 0.5)) < 1e-15);
  CHECK(test::quat_gap(nlerp(a, b, 1), b) < 1e-15);
  CHECK(norm(nlerp(a, b, 0.3)) == Approx(1));
}
