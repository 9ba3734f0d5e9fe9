// look_at by its definition: forward onto the direction, up onto up's part perpendicular
// to it; closed forms; the parallel case as the shortest turn. The matrix of the result is
// the lecture's formula written apart (reference.hpp's rows), not the code under test.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/errors.hpp"
#include "core/look_at.hpp"
#include "support/reference.hpp"

using namespace orient;

namespace {

// R v for a unit quaternion, written out as ((w^2 - u.u) v + 2 (u.v) u + 2 w (u x v)).
Vec3 turn(const Quat& q, const Vec3& v) {
  const Vec3 u(q.x, q.y, q.z);
  return (q.w * q.w - glm::dot(u, u)) * v + 2 * glm::dot(u, v) * u + 2 * q.w * glm::cross(u, v);
}

double gap(const Vec3& a, const Vec3& b) { return std::fmax(std::abs(a.x - b.x), std::fmax(std::abs(a.y - b.y), std::abs(a.z - b.z))); }

const Vec3 kAxes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

}  // namespace

TEST_CASE("look_at: forward onto the direction, up as near the up vector as it can be") {
  std::mt19937_64 rng(41);
  std::normal_distribution<double> g;
  for (const Vec3& f : kAxes) {
    for (const Vec3& u : kAxes) {
      if (glm::dot(f, u) != 0) continue;
      for (int n = 0; n < 200; ++n) {
        const Vec3 dir(g(rng), g(rng), g(rng)), up(g(rng), g(rng), g(rng));
        const LookAt l = look_at(dir, up, f, u);
        REQUIRE_FALSE(l.parallel);
        const Vec3 d = dir / std::sqrt(glm::dot(dir, dir));
        const Vec3 p = up - glm::dot(up, d) * d;
        CHECK(gap(turn(l.q, f), d) < 1e-15);
        CHECK(gap(turn(l.q, u), p / std::sqrt(glm::dot(p, p))) < 1e-14);
        CHECK(std::abs(l.q->w * l.q->w + l.q->x * l.q->x + l.q->y * l.q->y + l.q->z * l.q->z - 1) < 1e-15);
      }
    }
  }
}

TEST_CASE("look_at: closed forms with forward +y and up +z") {
  const Vec3 f(0, 1, 0), u(0, 0, 1);
  // Looking along +x is a quarter turn about z, clockwise from above: Rz(-90).
  CHECK(orient::test::quat_gap(look_at({3, 0, 0}, u, f, u).q, orient::test::from_axis(u, -kPi / 2)) < 1e-15);
  // Along -y: a half turn about z. Along +y with up +x: a quarter turn about y, Ry(90)
  // (z onto x), which keeps forward.
  CHECK(orient::test::quat_gap(look_at({0, -1, 0}, u, f, u).q, Quat(0, 0, 0, 1)) < 1e-15);
  CHECK(orient::test::quat_gap(look_at({0, 2, 0}, {1, 0, 0}, f, u).q, orient::test::from_axis(f, kPi / 2)) < 1e-15);
  // Up's length and its part along the direction do not matter.
  CHECK(orient::test::quat_gap(look_at({1, 1, 0}, {5, 5, 7}, f, u).q, look_at({1, 1, 0}, u, f, u).q) < 1e-15);
}

TEST_CASE("look_at: a direction parallel to up takes the shortest turn from forward to it") {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> g;
  const Vec3 f(0, 1, 0), u(0, 0, 1);
  for (int n = 0; n < 200; ++n) {
    const Vec3 dir(g(rng), g(rng), g(rng));
    const LookAt l = look_at(dir, (n % 2 != 0 ? -2.5 : 0.5) * dir, f, u);
    CHECK(l.parallel);
    const Vec3 d = dir / std::sqrt(glm::dot(dir, dir));
    CHECK(gap(turn(l.q, f), d) < 1e-15);
    // The shortest turn: about f x d (the vector part is along it), by the angle between.
    const Vec3 axis = glm::cross(f, d), v(l.q->x, l.q->y, l.q->z);
    CHECK(glm::length(glm::cross(v, axis)) < 1e-15);
    CHECK(std::abs(2 * std::atan2(glm::length(v), l.q->w) - std::acos(glm::dot(f, d))) < 1e-12);
  }
  // Straight up: Rx(90); straight back along up: a half turn about up.
  CHECK(orient::test::quat_gap(look_at({0, 0, 1}, u, f, u).q, orient::test::from_axis({1, 0, 0}, kPi / 2)) < 1e-15);
  const LookAt back = look_at({0, -1, 0}, {0, 1, 0}, f, u);
  CHECK(back.parallel);
  CHECK(orient::test::quat_gap(back.q, Quat(0, 0, 0, 1)) < 1e-15);
}

TEST_CASE("look_at: a zero or non-finite direction or up is an invalid value, not a NaN") {
  const Vec3 f(0, 1, 0), u(0, 0, 1);
  CHECK_THROWS_AS(look_at({0, 0, 0}, u, f, u), InvalidValue);
  CHECK_THROWS_AS(look_at({1, 0, 0}, {0, 0, 0}, f, u), InvalidValue);
  CHECK_THROWS_AS(look_at({INFINITY, 0, 0}, u, f, u), InvalidValue);
  try {
    look_at({1, 0, 0}, {0, 0, 0}, f, u);
  } catch (const InvalidValue& e) {
    CHECK(e.value_index() == 3);
  }
}
