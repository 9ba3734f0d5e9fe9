// Keyframe tracks: each method's sample between keyframes, with values derived by hand.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/keyframes.hpp"

using namespace orient;

namespace {
// (kPi: orient's, 3.14159265358979323846 rounded, visible through core/types.hpp.)
Keyframe key(double t, const UnitQuat& q, Vec3 pos = Vec3(0.0), std::vector<double> extra = {}, Vec3 angles = Vec3(0.0)) {
  return Keyframe{t, q, q, angles, pos, std::move(extra)};
}
const UnitQuat kIdentity = UnitQuat::assume(Quat(1, 0, 0, 0));
const UnitQuat kZ90 = UnitQuat::assume(Quat(std::cos(kPi / 4), 0, 0, std::sin(kPi / 4)));
}  // namespace

TEST_CASE("keyframes: slerp halfway between the identity and 90 about z is 45 about z, positions linearly") {
  const std::vector<Keyframe> w = {key(0, kIdentity, Vec3(0, 0, 0), {10}), key(2, kZ90, Vec3(2, 4, 6), {20})};
  const Segment s(w, 0, InterpMethod::slerp, EulerOrder{}, AngleUnit::degrees);
  const Quat q = s.rotation(0.5);
  CHECK(std::abs(q.w - std::cos(kPi / 8)) < 1e-15);
  CHECK(std::abs(q.z - std::sin(kPi / 8)) < 1e-15);
  CHECK(s.position(0.5) == Vec3(1, 2, 3));
  std::vector<double> extra;
  s.extras(0.25, extra);
  REQUIRE(extra.size() == 1);
  CHECK(extra[0] == 12.5);
  CHECK_FALSE(s.angles(0.5).has_value());  // slerp's angles come from the rotation
}

TEST_CASE("keyframes: step holds each keyframe until the next, angles and translation too") {
  const std::vector<Keyframe> w = {key(0, kIdentity, Vec3(1, 1, 1), {}, Vec3(0, 0, 5)),
                                   key(1, kZ90, Vec3(2, 2, 2), {}, Vec3(0, 0, 90))};
  const Segment s(w, 0, InterpMethod::step, EulerOrder{}, AngleUnit::degrees);
  CHECK(s.rotation(0.999).quat() == kIdentity.quat());
  CHECK(s.rotation(1).quat() == kZ90.quat());
  CHECK(s.position(0.5) == Vec3(1, 1, 1));
  CHECK(*s.angles(0.5) == Vec3(0, 0, 5));
}

TEST_CASE("keyframes: the Euler method moves each angle linearly, past 180 when the keyframes do") {
  const std::vector<Keyframe> w = {key(0, kIdentity, Vec3(0.0), {}, Vec3(0, 0, 190)),
                                   key(1, kIdentity, Vec3(0.0), {}, Vec3(0, 0, 350))};
  const Segment s(w, 0, InterpMethod::euler, EulerOrder{}, AngleUnit::degrees);
  CHECK(*s.angles(0.5) == Vec3(0, 0, 270));
  const Quat q = s.rotation(0.5);  // 270 about z: (cos 135, 0, 0, sin 135)
  CHECK(std::abs(q.w - std::cos(0.75 * kPi)) < 1e-15);
  CHECK(std::abs(q.z - std::sin(0.75 * kPi)) < 1e-15);
}

TEST_CASE("keyframes: squad's translation is the C1 cubic with the three-point parabola's slopes") {
  // x = t^2 at t = 0, 1, 2. In the first segment the slope at t = 0 is the chord's (1) and
  // at t = 1 the parabola's through the three keyframes (2); the Hermite cubic at u = 1/2 is
  // h00 0 + h10 1 + h01 1 + h11 2 = 0.125 + 0.5 - 0.25 = 0.375.
  const std::vector<Keyframe> w = {key(0, kIdentity, Vec3(0, 0, 0)), key(1, kIdentity, Vec3(1, 0, 0)),
                                   key(2, kIdentity, Vec3(4, 0, 0))};
  const Segment first(w, 0, InterpMethod::squad, EulerOrder{}, AngleUnit::degrees);
  CHECK(std::abs(first.position(0.5).x - 0.375) < 1e-15);
  CHECK(first.position(0) == Vec3(0, 0, 0));
  CHECK(first.position(1) == Vec3(1, 0, 0));
  // The second segment: slope 2 at t = 1, the chord's (3) at t = 2:
  // 1 h00 + 2 h10 + 4 h01 + 3 h11 at u = 1/2 = 0.5 + 0.25 + 2 - 0.375 = 2.375.
  const Segment second(w, 1, InterpMethod::squad, EulerOrder{}, AngleUnit::degrees);
  CHECK(std::abs(second.position(0.5).x - 2.375) < 1e-15);
}
