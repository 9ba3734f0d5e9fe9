#include <catch2/catch.hpp>
#include <random>

#include "core/interpolate.hpp"
#include "core/quaternion.hpp"
#include "support/reference.hpp"

using namespace orient;
using orient::test::kPi;

TEST_CASE("slerp: halfway from identity to 90 degrees about z is 45 degrees about z") {
  const UnitQuat a = test::unit(1, 0, 0, 0), b = test::from_axis(Vec3(0, 0, 1), kPi / 2);
  CHECK(test::quat_gap(slerp(a, b, 0.5), test::from_axis(Vec3(0, 0, 1), kPi / 4)) < test::kFewUlps);
  CHECK(test::quat_gap(slerp(a, b, 0.25), test::from_axis(Vec3(0, 0, 1), kPi / 8)) < test::kFewUlps);
}

TEST_CASE("slerp: endpoints are the keyframes") {
  std::mt19937_64 rng(17);
  for (int n = 0; n < 50; ++n) {
    const UnitQuat a = test::random_quat(rng), b = test::random_quat(rng);
    CHECK(test::quat_gap(slerp(a, b, 0), a) < 1e-15);
    CHECK(test::quat_gap(slerp(a, b, 1), b) < 1e-15);
  }
}

TEST_CASE("slerp: shortest arc, the same for b and -b") {
  const UnitQuat a = test::unit(1, 0, 0, 0), b = test::from_axis(Vec3(1, 0, 0), 3.0);
  const UnitQuat m1 = slerp(a, b, 0.5), m2 = slerp(a, -b, 0.5);
  CHECK(test::quat_gap(m1, m2) < test::kFewUlps);
  CHECK(angle_between(a, m1) == Approx(1.5));
}

TEST_CASE("slerp: exact for nearly equal rotations") {
  const UnitQuat a = test::from_axis(Vec3(0, 1, 0), 0.3);
  const UnitQuat b = test::from_axis(Vec3(0, 1, 0), 0.3 + 1e-12);
  CHECK(test::quat_gap(slerp(a, b, 0.5), test::from_axis(Vec3(0, 1, 0), 0.3 + 5e-13)) < test::kFewUlps);
}

TEST_CASE("nlerp: normalised, shortest arc, endpoints, and the same midpoint as slerp") {
  const UnitQuat a = test::unit(1, 0, 0, 0), b = test::from_axis(Vec3(0, 0, 1), kPi / 2);
  // The midpoint of a symmetric pair lies on the same great circle halfway.
  CHECK(test::quat_gap(nlerp(a, b, 0.5), slerp(a, b, 0.5)) < 1e-15);
  CHECK(test::quat_gap(nlerp(a, -b, 0.5), slerp(a, b, 0.5)) < 1e-15);
  CHECK(test::quat_gap(nlerp(a, b, 1), b) < 1e-15);
  CHECK(norm(nlerp(a, b, 0.3)) == Approx(1));
}

namespace {
// Angular velocity (body frame, radians per unit time) of a curve q(t) by a one-sided
// finite difference: 2 log(q(t)^-1 q(t + h)) / h.
template <class Curve>
Vec3 velocity(Curve q, double t, double h) {
  const Quat d = canonical(product(conjugate(q(t)), q(t + h)));
  const Vec3 v(d.x, d.y, d.z);
  const double s = glm::length(v);
  return s == 0 ? Vec3(0.0) : (2 * std::atan2(s, d.w) / s / h) * v;
}
}  // namespace

TEST_CASE("log_unit and exp_pure: inverse of each other, (theta/2) u, exact near identity") {
  const UnitQuat q = test::from_axis(Vec3(0, 0, 1), 1.2);
  const Vec3 l = log_unit(q);
  CHECK(l.z == Approx(0.6));
  CHECK(test::quat_gap(exp_pure(l), q) < test::kFewUlps);
  CHECK(log_unit(test::from_axis(Vec3(1, 0, 0), 2e-12)).x == Approx(1e-12).epsilon(1e-12));
}

TEST_CASE("squad: passes through its keyframes, exactly at u = 0 and u = 1") {
  std::mt19937_64 rng(31);
  const UnitQuat a = test::random_quat(rng), b0 = test::random_quat(rng);
  const UnitQuat b = glm::dot(a.quat(), b0.quat()) < 0 ? -b0 : b0;
  const UnitQuat sa = squad_tangent(test::random_quat(rng), a, b, 1, 1);
  const UnitQuat sb = squad_tangent(a, b, b, 1, 1);
  CHECK(test::quat_gap(squad(a, b, sa, sb, 0), a) < test::kFewUlps);
  CHECK(test::quat_gap(squad(a, b, sa, sb, 1), b) < test::kFewUlps);
}

TEST_CASE("squad_tangent: even spacing is Shoemake's q exp(-(log(q^-1 next) + log(q^-1 prev))/4)") {
  const UnitQuat prev = test::from_axis(Vec3(1, 0, 0), 0.3), q = test::from_axis(Vec3(0, 1, 0), 0.5);
  const UnitQuat next = test::from_axis(Vec3(0, 0, 1), 0.9);
  const Vec3 a = log_unit(canonical(product(conjugate(q), next)));
  const Vec3 b = log_unit(canonical(product(conjugate(q), prev)));
  const UnitQuat shoemake = product(q, exp_pure(-(a + b) / 4.0));
  CHECK(test::quat_gap(squad_tangent(prev, q, next, 2, 2), shoemake) < test::kFewUlps);
}

TEST_CASE("squad: angular velocity continuous in time at unevenly spaced keyframes") {
  // Keyframes at t = 0, 1, 4 (uneven), rotations about different axes.
  const double t0 = 0, t1 = 1, t2 = 4, t3 = 5;
  const UnitQuat q0 = test::from_axis(Vec3(1, 0, 0), 0.0), q1 = test::from_axis(Vec3(0, 1, 1), 0.8);
  const UnitQuat q2 = test::from_axis(Vec3(1, 1, 0), 1.7), q3 = test::from_axis(Vec3(0, 0, 1), 2.0);
  auto curve = [&](bool adapted) {
    auto tangent = [&](const UnitQuat& p, const UnitQuat& q, const UnitQuat& n, double dp, double dn) {
      return adapted ? squad_tangent(p, q, n, dp, dn) : squad_tangent(p, q, n, 1, 1);
    };
    const UnitQuat s0 = q0, s1 = tangent(q0, q1, q2, t1 - t0, t2 - t1);
    const UnitQuat s2 = tangent(q1, q2, q3, t2 - t1, t3 - t2), s3 = q3;
    return [=](double t) {
      if (t < t1) return squad(q0, q1, s0, s1, (t - t0) / (t1 - t0));
      if (t < t2) return squad(q1, q2, s1, s2, (t - t1) / (t2 - t1));
      return squad(q2, q3, s2, s3, (t - t2) / (t3 - t2));
    };
  };
  const double h = 1e-6;
  for (double knot : {t1, t2}) {
    INFO("keyframe at t = " << knot);
    const auto smooth = curve(true);
    const Vec3 left = velocity(smooth, knot - h, h), right = velocity(smooth, knot, h);
    CHECK(glm::length(left - right) < 1e-4 * glm::length(right));
    // Shoemake's even-spacing tangents on these uneven keyframes jump in velocity.
    const auto plain = curve(false);
    const Vec3 l2 = velocity(plain, knot - h, h), r2 = velocity(plain, knot, h);
    CHECK(glm::length(l2 - r2) > 0.05 * glm::length(r2));
  }
}

TEST_CASE("slerp: at a dot product of exactly 0 the path is b as given, whatever rounding says of a^-1 b") {
  // b orthogonal to a in 4D (the rotations 180 degrees apart): halfway is (a + b)/sqrt 2.
  // Rounding makes the w of a^-1 b a few 1e-17 off 0 in either direction; the choice of
  // arc follows the dot product the man page and explain state, not that w.
  std::mt19937_64 gen(2);
  std::normal_distribution<double> n(0, 1);
  int ties = 0, disagreements = 0;
  for (int k = 0; k < 20000; ++k) {
    const UnitQuat a = orient::normalize(Quat(n(gen), n(gen), n(gen), n(gen)));
    // (b's components are a's, permuted and signed: |b| is |a|, exactly.)
    const UnitQuat b = test::unit(-a->x, a->w, -a->z, a->y);  // a . b = 0 in exact arithmetic
    if (glm::dot(a.quat(), b.quat()) != 0) continue;
    ++ties;
    if (orient::product(orient::conjugate(a), b)->w < 0) ++disagreements;
    const Quat h = slerp(a, b, 0.5), want = (a.quat() + b.quat()) / std::sqrt(2.0);
    CHECK(std::abs(h.w - want.w) + std::abs(h.x - want.x) + std::abs(h.y - want.y) + std::abs(h.z - want.z) < 1e-14);
  }
  CHECK(ties > 1000);
  CHECK(disagreements > 0);  // (the cases this test is about)
}
