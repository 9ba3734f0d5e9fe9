#include <catch2/catch.hpp>

#include "core/errors.hpp"
#include "core/quaternion.hpp"
#include "support/reference.hpp"

using namespace orient;
using orient::test::kPi;

namespace {
// The lecture's product written out component by component, independent of product().
Quat lecture_product(const Quat& a, const Quat& b) {
  const Vec3 u1(a.x, a.y, a.z), u2(b.x, b.y, b.z);
  const double s = a.w * b.w - (u1.x * u2.x + u1.y * u2.y + u1.z * u2.z);
  const Vec3 cross(u1.y * u2.z - u1.z * u2.y, u1.z * u2.x - u1.x * u2.z,
                   u1.x * u2.y - u1.y * u2.x);
  const Vec3 u = a.w * u2 + b.w * u1 + cross;
  return {s, u.x, u.y, u.z};
}
const Quat I(0, 1, 0, 0), J(0, 0, 1, 0), K(0, 0, 0, 1), ONE(1, 0, 0, 0);
bool same(const Quat& a, const Quat& b) {
  return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
}
}  // namespace

TEST_CASE("product: i j k multiply as Hamilton's rules say") {
  CHECK(same(product(I, I), -ONE));
  CHECK(same(product(J, J), -ONE));
  CHECK(same(product(K, K), -ONE));
  CHECK(same(product(I, J), K));
  CHECK(same(product(J, K), I));
  CHECK(same(product(K, I), J));
  CHECK(same(product(J, I), -K));
  CHECK(same(product(K, J), -I));
  CHECK(same(product(I, K), -J));
}

TEST_CASE("product: agrees with the lecture's (s1s2 - u1.u2, s1u2 + s2u1 + u1 x u2)") {
  std::mt19937_64 rng(7);
  for (int n = 0; n < 100; ++n) {
    const Quat a = test::random_quat(rng), b = test::random_quat(rng);
    const Quat p = product(a, b), r = lecture_product(a, b);
    for (int c = 0; c < 4; ++c) CHECK(p[c] == Approx(r[c]).margin(1e-15));
  }
}

TEST_CASE("conjugate, norm and inverse: q qbar = |q|^2 and q q^-1 = 1") {
  const Quat q(1, 2, 3, 4);
  CHECK(same(conjugate(q), Quat(1, -2, -3, -4)));
  CHECK(norm(q) == Approx(std::sqrt(30.0)));
  const Quat qq = product(q, conjugate(q));
  CHECK(qq.w == Approx(30));
  CHECK(qq.x == 0);
  const Quat one = product(q, inverse(q));
  CHECK(one.w == Approx(1));
  CHECK(one.x == Approx(0).margin(1e-16));
  CHECK(one.y == Approx(0).margin(1e-16));
  CHECK(one.z == Approx(0).margin(1e-16));
}

TEST_CASE("normalize and inverse: a zero quaternion is invalid, not a NaN") {
  CHECK_THROWS_AS(normalize(Quat(0, 0, 0, 0)), InvalidValue);
  CHECK_THROWS_AS(inverse(Quat(0, 0, 0, 0)), InvalidValue);
  CHECK_THROWS_WITH(normalize(Quat(0, 0, 0, 0)), Catch::Contains("zero quaternion"));
  const Quat n = normalize(Quat(0, 3, 0, 4));
  CHECK(n.x == Approx(0.6));
  CHECK(n.z == Approx(0.8));
}

TEST_CASE("canonical: w >= 0, and at w = 0 the first non-zero component positive") {
  CHECK(same(canonical(Quat(-0.5, 0.5, -0.5, 0.5)), Quat(0.5, -0.5, 0.5, -0.5)));
  CHECK(same(canonical(Quat(0, -1, 0, 0)), Quat(0, 1, 0, 0)));
  CHECK(same(canonical(Quat(0, 0, -0.6, 0.8)), Quat(0, 0, 0.6, -0.8)));
  CHECK(same(canonical(Quat(0.5, -0.5, -0.5, -0.5)), Quat(0.5, -0.5, -0.5, -0.5)));
  CHECK(!std::signbit(canonical(Quat(-1, 0, 0, 0)).x));  // never -0
}

TEST_CASE("rotate: 90 degrees about z takes x to y, and y to -x") {
  const UnitQuat q = test::from_axis(Vec3(0, 0, 1), kPi / 2);
  const Vec3 a = rotate(q, Vec3(1, 0, 0));
  CHECK(a.x == Approx(0).margin(1e-15));
  CHECK(a.y == Approx(1));
  const Vec3 b = rotate(q, Vec3(0, 1, 0));
  CHECK(b.x == Approx(-1));
  CHECK(b.y == Approx(0).margin(1e-15));
}

TEST_CASE("rotate: equals the vector part of q p q^-1 with p = (0, v)") {
  std::mt19937_64 rng(11);
  for (int n = 0; n < 100; ++n) {
    const UnitQuat q = test::random_quat(rng);
    const Vec3 v(1.5, -2, 0.25);
    const Quat p = lecture_product(lecture_product(q, Quat(0, v.x, v.y, v.z)), conjugate(q));
    const Vec3 r = rotate(q, v);
    CHECK(p.w == Approx(0).margin(1e-14));
    CHECK(r.x == Approx(p.x).margin(1e-14));
    CHECK(r.y == Approx(p.y).margin(1e-14));
    CHECK(r.z == Approx(p.z).margin(1e-14));
  }
}

TEST_CASE("angle_between: q and -q are 0 apart, and tiny and 180-degree gaps are exact") {
  const UnitQuat a = test::from_axis(Vec3(1, 2, 3), 0.7);
  CHECK(angle_between(a, -a) == 0);
  CHECK(angle_between(test::unit(1, 0, 0, 0), test::from_axis(Vec3(0, 1, 0), 1e-9)) ==
        Approx(1e-9).epsilon(1e-12));
  CHECK(angle_between(test::unit(1, 0, 0, 0), test::unit(0, 1, 0, 0)) == Approx(kPi));
  CHECK(angle_between(a, product(a, test::from_axis(Vec3(0, 0, 1), 0.25))) == Approx(0.25));
}

TEST_CASE("sincos: integer degrees at multiples of 90 give exact zeros and ones") {
  for (double d : {0.0, 90.0, 180.0, 270.0, -90.0, -180.0, 360.0, 450.0, -720.0}) {
    const SinCos sc = sincos(d, AngleUnit::degrees);
    CHECK(sc.sin == std::round(std::sin(d * kPi / 180)));
    CHECK(sc.cos == std::round(std::cos(d * kPi / 180)));
  }
  for (double d : {1.0, 22.5, 45.0, 89.0, 135.0, -30.0, 1000.0}) {
    const SinCos sc = sincos(d, AngleUnit::degrees);
    CHECK(sc.sin == Approx(std::sin(d * kPi / 180)).margin(1e-15));
    CHECK(sc.cos == Approx(std::cos(d * kPi / 180)).margin(1e-15));
  }
}

TEST_CASE("axis_rotation: the lecture's (cos theta/2, sin theta/2 u) about x, y and z") {
  const Quat x = axis_rotation(0, 45, AngleUnit::degrees);
  CHECK(x.w == 0.9238795325112867);
  CHECK(x.x == 0.3826834323650898);
  const Quat y = axis_rotation(1, kPi / 4, AngleUnit::radians);
  CHECK(y.y == Approx(0.3826834323650898).epsilon(1e-15));
  CHECK(same(axis_rotation(2, 180, AngleUnit::degrees), K));
}

TEST_CASE("renormalize: unit to rounding is left alone, a few ulps off is corrected") {
  const double r = 0.70710678118654757;  // sqrt(1/2) correctly rounded: |q|^2 = 1 + 2.2e-16
  CHECK(same(renormalize(Quat(r, r, 0, 0)), Quat(r, r, 0, 0)));
  // (0.5 + 1 ulp) x 4: |q|^2 = 1 + 4.4e-16, corrected to exactly 0.5.
  const double h = 0.50000000000000011;
  CHECK(same(renormalize(Quat(h, h, h, -h)), Quat(0.5, 0.5, 0.5, -0.5)));
  // 1e-9 off: one Newton step leaves an error of order 1e-18.
  const Quat q = renormalize(Quat(0.6 * (1 + 1e-9), 0.8 * (1 + 1e-9), 0, 0));
  CHECK(q.w == Approx(0.6).epsilon(1e-15));
  CHECK(q.x == Approx(0.8).epsilon(1e-15));
}

TEST_CASE("swing_twist: R = swing twist, the twist about the axis, the swing perpendicular") {
  // The defining properties on random rotations and axes, with the lecture's product
  // written out apart: q (taken w >= 0) = swing twist; twist = (cos a/2, sin a/2 u) for
  // the angle returned; swing's vector part perpendicular to u, and w >= 0 on both.
  std::mt19937_64 rng(19);
  for (int n = 0; n < 2000; ++n) {
    const UnitQuat q = orient::test::random_quat(rng);
    const Vec3 u = orient::test::random_unit(rng);
    const SwingTwist st = swing_twist(q, u);
    INFO("q " << q->w << " " << q->x << " " << q->y << " " << q->z << ", axis " << u.x << " " << u.y << " " << u.z);
    REQUIRE_FALSE(st.singular);
    const Quat want = q->w < 0 ? -q : q;
    const Quat back = lecture_product(st.swing, st.twist);
    CHECK(std::abs(back.w - want.w) < 1e-15);
    CHECK(std::abs(back.x - want.x) < 1e-15);
    CHECK(std::abs(back.y - want.y) < 1e-15);
    CHECK(std::abs(back.z - want.z) < 1e-15);
    const double c = std::cos(st.angle / 2), s = std::sin(st.angle / 2);
    CHECK(std::abs(st.twist->w - c) < 1e-15);
    CHECK(std::abs(st.twist->x - s * u.x) < 1e-15);
    CHECK(std::abs(st.twist->y - s * u.y) < 1e-15);
    CHECK(std::abs(st.twist->z - s * u.z) < 1e-15);
    CHECK(std::abs(st.swing->x * u.x + st.swing->y * u.y + st.swing->z * u.z) < 1e-15);
    CHECK(st.swing->w >= 0);
    CHECK(st.twist->w >= 0);
    CHECK(std::abs(st.angle) <= kPi);
  }
}

TEST_CASE("swing_twist: closed forms about z") {
  const Vec3 z(0, 0, 1);
  auto close = [](const Quat& a, const Quat& b) { return orient::test::quat_gap(a, b) < 1e-15; };
  // A turn about z is all twist, a turn about x all swing.
  const UnitQuat rz = orient::test::from_axis({0, 0, 1}, 0.7), rx = orient::test::from_axis({1, 0, 0}, -1.1);
  SwingTwist st = swing_twist(rz, z);
  CHECK(close(st.twist, rz));
  CHECK(close(st.swing, ONE));
  CHECK(std::abs(st.angle - 0.7) < 1e-15);
  st = swing_twist(rx, z);
  CHECK(close(st.twist, ONE));
  CHECK(close(st.swing, rx));
  // Ry(b) Rz(c) with |b| < 180: the swing Ry(b), the twist Rz(c).
  const UnitQuat ry = orient::test::from_axis({0, 1, 0}, 0.4), rz2 = orient::test::from_axis({0, 0, 1}, -2.5);
  st = swing_twist(UnitQuat::assume(lecture_product(ry, rz2)), z);
  CHECK(close(st.swing, ry));
  CHECK(close(st.twist, rz2));
  CHECK(std::abs(st.angle + 2.5) < 1e-15);
  // 120 degrees about (1, 1, 1) (x -> y -> z -> x) is Ry(90) after Rz(90).
  st = swing_twist(orient::test::unit(0.5, 0.5, 0.5, 0.5), z);
  CHECK(close(st.swing, orient::test::from_axis({0, 1, 0}, kPi / 2)));
  CHECK(close(st.twist, orient::test::from_axis({0, 0, 1}, kPi / 2)));
  // A half turn about z is a twist of +-180; -q is the same rotation and the same answer.
  st = swing_twist(orient::test::unit(0, 0, 0, -1), z);
  CHECK(std::abs(std::abs(st.angle) - kPi) < 1e-15);
  CHECK(close(st.swing, ONE));
  const SwingTwist neg = swing_twist(orient::test::unit(-0.6, 0, 0, 0.8), z);
  CHECK(std::abs(neg.angle - 2 * std::atan2(-0.8, 0.6)) < 1e-15);  // as (0.6, 0, 0, -0.8)
}

TEST_CASE("swing_twist: a half-turn swing takes the identity twist, and says so") {
  // Half turns about x and about (1, 1, 0)/sqrt 2: perpendicular to z, every twist fits.
  for (const UnitQuat& q : {orient::test::unit(0, 1, 0, 0),
                            orient::test::unit(0, std::sqrt(0.5), std::sqrt(0.5), 0),
                            orient::test::unit(1e-13, 1, 0, 0)}) {
    const SwingTwist st = swing_twist(q, Vec3(0, 0, 1));
    CHECK(st.singular);
    CHECK(same(st.twist, ONE));
    CHECK(same(st.swing, q));
    CHECK(st.angle == 0);
  }
  // Just outside the tolerance the twist is computed: a swing 1e-11 short of a half turn.
  CHECK_FALSE(swing_twist(orient::test::unit(1e-11, 1, 0, 0), Vec3(0, 0, 1)).singular);
}
