#include <catch2/catch.hpp>

#include <algorithm>

#include "core/diagnose.hpp"
#include "core/quaternion.hpp"
#include "support/reference.hpp"

using namespace orient;

namespace {
const EulerOrder kXYZ = *parse_euler_order("xyz");
// The rotation every wrong answer below is a wrong answer for: R(10, 20, 30), built from
// the standard matrices (reference.hpp), independent of the code under test.
UnitQuat expected() {
  return euler_to_quat(kXYZ, Vec3(10, 20, 30), AngleUnit::degrees);
}
// The mistakes whose readings of `values` give back the expected rotation.
std::vector<std::string> explains(Rep rep, std::vector<double> values, const Convention& c = {}) {
  std::vector<std::string> found;
  for (const Reading& r : readings(rep, values, c)) {
    if (degrees_apart(r.q, expected()) < 1e-9) found.push_back(r.mistake);
  }
  return found;
}
bool has(const std::vector<std::string>& v, const std::string& part) {
  return std::any_of(v.begin(), v.end(), [&](const std::string& s) { return s.find(part) != std::string::npos; });
}
}  // namespace

TEST_CASE("readings: a right answer is its own first reading, with no mistake") {
  const Quat q = expected();
  const auto e = explains(Rep::quat, {q.w, q.x, q.y, q.z});
  REQUIRE(!e.empty());
  CHECK(e.front().empty());
  CHECK(test::mat_gap(test::euler_matrix(kXYZ, Vec3(10, 20, 30) * (test::kPi / 180)),
                      test::elementary(2, 30 * test::kPi / 180) * test::elementary(1, 20 * test::kPi / 180) *
                          test::elementary(0, 10 * test::kPi / 180)) < 1e-15);
}

TEST_CASE("readings: the transposed matrix (row- versus column-vector convention)") {
  const Mat3 m = test::euler_matrix(kXYZ, Vec3(10, 20, 30) * (test::kPi / 180));
  const Mat3 t = glm::transpose(m);
  const std::vector<double> v = {element(t, 0, 0), element(t, 0, 1), element(t, 0, 2),
                                 element(t, 1, 0), element(t, 1, 1), element(t, 1, 2),
                                 element(t, 2, 0), element(t, 2, 1), element(t, 2, 2)};
  const auto e = explains(Rep::mat, v);
  REQUIRE(!e.empty());
  CHECK(e.front().find("transposed") != std::string::npos);
}

TEST_CASE("readings: the inverse, and scalar-last read as scalar-first") {
  const Quat q = expected();
  CHECK(has(explains(Rep::quat, {q.w, -q.x, -q.y, -q.z}), "inverse"));
  CHECK(has(explains(Rep::quat, {q.x, q.y, q.z, q.w}), "scalar-last (x y z w) read as scalar-first"));
}

TEST_CASE("readings: radians read as degrees, and degrees as radians") {
  const double k = test::kPi / 180;
  CHECK(has(explains(Rep::euler, {10 * k, 20 * k, 30 * k}), "radians read as degrees"));
  Convention rad;
  rad.unit = AngleUnit::radians;
  CHECK(has(explains(Rep::euler, {10, 20, 30}, rad), "degrees read as radians"));
}

TEST_CASE("readings: another sequence, intrinsic and extrinsic swapped, angles reversed") {
  const UnitQuat q = expected();
  for (const char* name : {"zyx", "yzx", "XZY", "zxz"}) {
    const EulerOrder o = *parse_euler_order(name);
    const Vec3 a = quat_to_euler(o, q).angles * (180 / test::kPi);
    INFO(name);
    const auto e = explains(Rep::euler, {a.x, a.y, a.z});
    CHECK(has(e, std::string("--order ") + name));
  }
  // (10, 20, 30) in XYZ (intrinsic) is another rotation; its angles read as xyz are wrong.
  const Vec3 in = quat_to_euler(*parse_euler_order("XYZ"), q).angles * (180 / test::kPi);
  CHECK(has(explains(Rep::euler, {in.x, in.y, in.z}), "intrinsic and extrinsic swapped: --order XYZ"));
  CHECK(has(explains(Rep::euler, {30, 20, 10}), "the angles in reverse order"));
}

TEST_CASE("identify: the lecture's airplane printout is the matrix read with --scalar-last") {
  // "Rotation Matrix = 0.55 0.82 0.06 / -0.43 0.22 0.87 / 0.71 -0.51 0.48" beside
  // "Quaternion = -0.46, -0.21, -0.41, 0.75": two-decimal readings, within their rounding.
  const std::vector<double> m = {0.55, 0.82, 0.06, -0.43, 0.22, 0.87, 0.71, -0.51, 0.48};
  const std::vector<double> q = {-0.46, -0.21, -0.41, 0.75};
  const double tol = rounding_degrees(Rep::mat, 2, {}) + rounding_degrees(Rep::quat, 2, {});
  const std::vector<Interpretation> found = identify(Rep::mat, m, Rep::quat, q, tol);
  REQUIRE(!found.empty());
  CHECK(found.front().flags == "--scalar-last");
  CHECK(!found.front().inverse);
  CHECK(found.front().degrees == Approx(1.04).margin(0.01));
  CHECK(identify(Rep::mat, m, Rep::quat, q, 0.15).empty());  // not within 3 decimals
}

TEST_CASE("rounding_degrees: rounding to d decimals, bounded by hand") {
  CHECK(rounding_degrees(Rep::quat, 3, {}) == Approx(4 * 0.0005 * 180 / test::kPi));
  CHECK(rounding_degrees(Rep::quat, 0, {}) == 0);
  CHECK(rounding_degrees(Rep::quat, 3, {}) < kCheckToleranceDegrees);
  CHECK(rounding_degrees(Rep::mat, 3, {}) < kCheckToleranceDegrees);
}

// judge(): check's verdict, with the numbers derived by hand. 90 degrees about z is
// (cos 45, 0, 0, sin 45) = (s, 0, 0, s), s = 1/sqrt(2); its matrix rows (0 -1 0), (1 0 0), (0 0 1).
namespace {
const double kS = 0.7071067811865476;
}

TEST_CASE("judge: a right answer in another representation is the same rotation") {
  const Verdict v = judge(Rep::euler, std::vector<double>{0, 0, 90}, Rep::quat, std::vector<double>{kS, 0, 0, kS}, {}, 0.15);
  CHECK(v.same);
  CHECK(v.degrees < 1e-9);
  CHECK(v.mistake.empty());
}

TEST_CASE("judge: the transposed matrix is 180 degrees off and named, with the inverse") {
  const Verdict v = judge(Rep::euler, std::vector<double>{0, 0, 90}, Rep::mat,
                          std::vector<double>{0, 1, 0, -1, 0, 0, 0, 0, 1}, {}, 0.15);
  CHECK_FALSE(v.same);
  CHECK(std::abs(v.degrees - 180) < 1e-9);
  CHECK(v.mistake.find("the matrix transposed") == 0);
  CHECK(v.mistake.find("; or the inverse (conjugate)") != std::string::npos);
  CHECK(v.mistake_degrees < 1e-9);
}

TEST_CASE("judge: scalar-last read as scalar-first, and a mistake in the question's values") {
  // 45 degrees about x: (cos 22.5, sin 22.5, 0, 0); the answer lists it x y z w.
  const double c = 0.9238795325112867, s = 0.3826834323650898;
  const Verdict v = judge(Rep::quat, std::vector<double>{c, s, 0, 0}, Rep::quat, std::vector<double>{s, 0, 0, c}, {}, 0.15);
  CHECK_FALSE(v.same);
  CHECK(v.mistake.find("scalar-last (x y z w) read as scalar-first (w x y z)") == 0);
  // The answer right, the question's angles read in radians: 90 radians about z.
  const Verdict q = judge(Rep::euler, std::vector<double>{0, 0, 90}, Rep::euler, std::vector<double>{0, 0, 90 * 180 / 3.14159265358979323846},
                          {}, 0.15);
  CHECK(q.mistake.find("in the question's values, ") != std::string::npos);
}

TEST_CASE("judge: one sign slipped in a matrix is the slip named") {
  // m12 given as +1: the rows (0 1 0), (1 0 0), (0 0 1), a reflection; its slip is m12's sign.
  const Verdict v = judge(Rep::euler, std::vector<double>{0, 0, 90}, Rep::mat,
                          std::vector<double>{0, 1, 0, 1, 0, 0, 0, 0, 1}, {}, 0.15);
  CHECK_FALSE(v.same);
  CHECK(v.mistake == "a slip: m12 with the wrong sign");
}

TEST_CASE("judge: one Euler angle wrong is named, with its expected value") {
  const Verdict v = judge(Rep::euler, std::vector<double>{10, 20, 30}, Rep::euler, std::vector<double>{10, 25, 30}, {}, 0.15);
  CHECK(v.mistake == "a slip: beta is wrong: expected 20");
  CHECK(v.mistake_degrees == -1);
}

TEST_CASE("judge_pose: the inverse pose is named, a translation apart is not the same pose") {
  Convention pose;
  pose.pose = true;
  // T = (90 about z, t = (1, 0, 0)); T^-1 = (-90 about z, -R^T t) = (-90, (0, 1, 0)) by hand.
  const std::vector<double> t = {1, 0, 0, kS, 0, 0, kS}, inverse = {0, 1, 0, kS, 0, 0, -kS};
  const Verdict v = judge_pose(Rep::quat, t, Rep::quat, inverse, pose, 0.15, 0.002);
  CHECK_FALSE(v.same);
  CHECK(v.mistake.find("the inverse pose") == 0);
  const Verdict off = judge_pose(Rep::quat, t, Rep::quat, std::vector<double>{1, 0, 0.01, kS, 0, 0, kS}, pose, 0.15, 0.002);
  CHECK_FALSE(off.same);
  CHECK(std::abs(off.distance - 0.01) < 1e-15);
  CHECK(off.degrees < 1e-9);
}
