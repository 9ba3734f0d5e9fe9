#include <catch2/catch.hpp>

#include "core/euler.hpp"
#include "core/quaternion.hpp"
#include "support/reference.hpp"

using namespace orient;
using orient::test::kPi;

namespace {
// The matrix of q by its action on the basis vectors (rotate() is tested on its own).
Mat3 action(const UnitQuat& q) {
  Mat3 m;
  for (int c = 0; c < 3; ++c) {
    Vec3 e(0.0);
    e[c] = 1;
    m[c] = rotate(q, e);
  }
  return m;
}
}  // namespace

TEST_CASE("parse_euler_order: the 12 sequences in both cases, nothing else") {
  for (const char* ok : {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy",
                         "zxz", "zyz", "XYZ", "ZYZ"}) {
    INFO(ok);
    REQUIRE(parse_euler_order(ok));
    CHECK(parse_euler_order(ok)->name() == ok);
  }
  CHECK(parse_euler_order("XYZ")->intrinsic);
  CHECK(!parse_euler_order("xyz")->intrinsic);
  for (const char* bad : {"", "xy", "xyzx", "xxy", "xyy", "xYz", "abc", "xy1", "XyZ"}) {
    INFO(bad);
    CHECK(!parse_euler_order(bad));
  }
  CHECK(all_euler_orders().size() == 24);
}

TEST_CASE("euler_to_quat: xyz (0, 0, 90) is 90 degrees about z") {
  const Quat q = euler_to_quat(*parse_euler_order("xyz"), Vec3(0, 0, 90), AngleUnit::degrees);
  CHECK(q.w == Approx(std::sqrt(0.5)));
  CHECK(q.x == 0);
  CHECK(q.y == 0);
  CHECK(q.z == Approx(std::sqrt(0.5)));
}

TEST_CASE("euler_to_quat: all 24 conventions are the products of the standard matrices") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (const EulerOrder& o : all_euler_orders()) {
    for (int n = 0; n < 20; ++n) {
      const Vec3 t(angle(rng), angle(rng), angle(rng));
      INFO(o.name() << " " << t.x << " " << t.y << " " << t.z);
      const UnitQuat q = euler_to_quat(o, t, AngleUnit::radians);
      CHECK(test::mat_gap(action(q), test::euler_matrix(o, t)) < 1e-14);
    }
  }
}

TEST_CASE("euler_to_quat: intrinsic XYZ (a, b, c) is extrinsic zyx (c, b, a)") {
  const Vec3 t(0.3, -1.1, 2.5);
  const Quat a = euler_to_quat(*parse_euler_order("XYZ"), t, AngleUnit::radians);
  const Quat b = euler_to_quat(*parse_euler_order("zyx"), Vec3(t.z, t.y, t.x), AngleUnit::radians);
  CHECK(test::quat_gap(a, b) < 1e-15);
}

TEST_CASE("quat_to_euler: recovers angles in range for all 24 conventions") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> outer(-kPi + 1e-6, kPi);
  for (const EulerOrder& o : all_euler_orders()) {
    std::uniform_real_distribution<double> middle =
        o.proper() ? std::uniform_real_distribution<double>(0.01, kPi - 0.01)
                   : std::uniform_real_distribution<double>(-kPi / 2 + 0.01, kPi / 2 - 0.01);
    for (int n = 0; n < 50; ++n) {
      const Vec3 t(outer(rng), middle(rng), outer(rng));
      INFO(o.name() << " " << t.x << " " << t.y << " " << t.z);
      const EulerAngles e = quat_to_euler(o, euler_to_quat(o, t, AngleUnit::radians));
      CHECK(!e.gimbal_lock);
      CHECK(e.angles.x == Approx(t.x).margin(1e-12));
      CHECK(e.angles.y == Approx(t.y).margin(1e-12));
      CHECK(e.angles.z == Approx(t.z).margin(1e-12));
    }
  }
}

TEST_CASE("quat_to_euler: first and third angles over 180 exclusive to 180, middle within 90 or 0 to 180") {
  std::mt19937_64 rng(9);
  for (const EulerOrder& o : all_euler_orders()) {
    for (int n = 0; n < 100; ++n) {
      const UnitQuat q = test::random_quat(rng);
      const EulerAngles e = quat_to_euler(o, q);
      INFO(o.name());
      CHECK(e.angles.x > -kPi);
      CHECK(e.angles.x <= kPi);
      CHECK(e.angles.z > -kPi);
      CHECK(e.angles.z <= kPi);
      if (o.proper()) {
        CHECK(e.angles.y >= 0);
        CHECK(e.angles.y <= kPi);
      } else {
        CHECK(e.angles.y >= -kPi / 2);
        CHECK(e.angles.y <= kPi / 2);
      }
      CHECK(test::mat_gap(test::euler_matrix(o, e.angles), action(q)) < 1e-13);
    }
  }
}

TEST_CASE("quat_to_euler: at gimbal lock the third angle is 0 and the rotation is kept") {
  for (const EulerOrder& o : all_euler_orders()) {
    const std::vector<double> singular =
        o.proper() ? std::vector<double>{0.0, 180.0} : std::vector<double>{90.0, -90.0};
    for (double mid : singular) {
      const Vec3 t(30, mid, 20);
      INFO(o.name() << " middle " << mid);
      const UnitQuat q = euler_to_quat(o, t, AngleUnit::degrees);
      const EulerAngles e = quat_to_euler(o, q);
      CHECK(e.gimbal_lock);
      CHECK(e.angles.z == 0);
      CHECK(e.angles.y == Approx(mid * kPi / 180).margin(1e-12));
      CHECK(test::quat_gap(euler_to_quat(o, e.angles, AngleUnit::radians), q) < 1e-12);
    }
  }
}

TEST_CASE("quat_to_euler: xyz lock by hand: (30, 90, 20) is (10, 90, 0) and (30, -90, 20) is (50, -90, 0)") {
  // R = Rz(c) Ry(90) Rx(a) = Ry(90) Rx(a - c): only a - c is defined at +90; a + c at -90.
  const EulerOrder o = *parse_euler_order("xyz");
  const EulerAngles up = quat_to_euler(o, euler_to_quat(o, Vec3(30, 90, 20), AngleUnit::degrees));
  CHECK(up.angles.x * 180 / kPi == Approx(10));
  const EulerAngles down =
      quat_to_euler(o, euler_to_quat(o, Vec3(30, -90, 20), AngleUnit::degrees));
  CHECK(down.angles.x * 180 / kPi == Approx(50));
}

TEST_CASE("quat_to_euler: 180 degrees about an axis in every sequence") {
  for (const EulerOrder& o : all_euler_orders()) {
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 u(0.0);
      u[axis] = 1;
      const UnitQuat q = test::from_axis(u, kPi);
      INFO(o.name() << " axis " << axis);
      const EulerAngles e = quat_to_euler(o, q);
      CHECK(test::quat_gap(euler_to_quat(o, e.angles, AngleUnit::radians), q) < 1e-12);
    }
  }
}

TEST_CASE("parse_euler_order: transforms3d's axes names, s static and r rotating") {
  using orient::parse_euler_order;
  // s + axes is the extrinsic sequence, r + axes the intrinsic one, the angles in the
  // order named: rzyx (yaw, pitch, roll) is Rz(a) Ry(b) Rx(c), orient's ZYX.
  CHECK(parse_euler_order("sxyz") == parse_euler_order("xyz"));
  CHECK(parse_euler_order("szxz") == parse_euler_order("zxz"));
  CHECK(parse_euler_order("rzyx") == parse_euler_order("ZYX"));
  CHECK(parse_euler_order("rxyx") == parse_euler_order("XYX"));
  for (const char* bad : {"sXYZ", "rZYX", "sxy", "txyz", "sxxz", "Sxyz", "sxyzz"}) {
    INFO(bad);
    CHECK_FALSE(parse_euler_order(bad).has_value());
  }
  // A quarter turn about z, first of rzyx's angles: (cos 45, 0, 0, sin 45).
  const orient::Quat q = orient::euler_to_quat(*parse_euler_order("rzyx"), {90, 0, 0}, orient::AngleUnit::degrees);
  CHECK(q.w == Approx(std::sqrt(0.5)).margin(1e-15));
  CHECK(q.z == Approx(std::sqrt(0.5)).margin(1e-15));
  CHECK(q.x == 0);
  CHECK(q.y == 0);
}
