// The lecture's numerical examples (shared/LECTURE.md), one TEST_CASE each, through the
// core library. 17-digit values were computed independently (scipy); the lecture's own
// printouts are two-decimal readings and are compared at the tolerance stated with them.
#include <catch2/catch.hpp>

#include "core/axis_angle.hpp"
#include "core/euler.hpp"
#include "core/interpolate.hpp"
#include "core/matrix.hpp"
#include "core/quaternion.hpp"
#include "core/representation.hpp"
#include "support/reference.hpp"

using namespace orient;
using orient::test::kPi;

namespace {
constexpr double kExact = 1e-15;  // 17-digit reference values: a few ulps
const EulerOrder kXYZ = *parse_euler_order("xyz");
const EulerOrder kIntrinsicXYZ = *parse_euler_order("XYZ");

void check_quat(const Quat& q, double w, double x, double y, double z, double tol) {
  CHECK(q.w == Approx(w).margin(tol));
  CHECK(q.x == Approx(x).margin(tol));
  CHECK(q.y == Approx(y).margin(tol));
  CHECK(q.z == Approx(z).margin(tol));
}
}  // namespace

TEST_CASE("lecture, Quaternions: i^2 = j^2 = k^2 = -1, ij = k, jk = i, ki = j, ji = -k") {
  const Quat i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  check_quat(product(i, j), 0, 0, 0, 1, 0);  // compose 0 1 0 0  0 0 1 0 = 0 0 0 1
  check_quat(product(i, i), -1, 0, 0, 0, 0);  // compose 0 1 0 0  0 1 0 0 = -1 0 0 0
  check_quat(product(j, j), -1, 0, 0, 0, 0);
  check_quat(product(k, k), -1, 0, 0, 0, 0);
  check_quat(product(j, k), 0, 1, 0, 0, 0);
  check_quat(product(k, i), 0, 0, 1, 0, 0);
  check_quat(product(j, i), 0, 0, 0, -1, 0);
  check_quat(product(k, j), 0, -1, 0, 0, 0);
  check_quat(product(i, k), 0, 0, -1, 0, 0);
}

TEST_CASE("lecture, Quaternions: q1q2 = (s1s2 - u1.u2, s1u2 + s2u1 + u1 x u2) by hand") {
  // (1, (2,3,4)) (5, (6,7,8)): s = 5 - (12+21+32) = -60; u = (6,7,8) + 5(2,3,4) + (-4,8,-4).
  check_quat(product(Quat(1, 2, 3, 4), Quat(5, 6, 7, 8)), -60, 12, 30, 24, 0);
}

TEST_CASE("lecture, Quaternions: conjugate, |q|^2 = q qbar = s^2 + |u|^2, q^-1 = qbar/|q|^2") {
  const Quat q(1, 2, 3, 4);
  check_quat(conjugate(q), 1, -2, -3, -4, 0);
  check_quat(product(q, conjugate(q)), 30, 0, 0, 0, 0);
  check_quat(inverse(q), 1.0 / 30, -2.0 / 30, -3.0 / 30, -4.0 / 30, kExact);
}

TEST_CASE("lecture, Quaternion and Rotation: R_q(p) = (s^2 - u.u)v + 2u(u.v) + 2s(u x v)") {
  // q = (cos 60, sin 60 (0,0,1)) rotates by 120 degrees about z: x -> (cos 120, sin 120, 0).
  const UnitQuat q = test::unit(std::cos(kPi / 3), 0, 0, std::sin(kPi / 3));
  const Vec3 r = rotate(q, Vec3(1, 0, 0));
  CHECK(r.x == Approx(-0.5).margin(kExact));
  CHECK(r.y == Approx(std::sqrt(3.0) / 2).margin(kExact));
  CHECK(r.z == Approx(0).margin(kExact));
}

TEST_CASE("lecture, Composing Rotations: q followed by q' is q'' = q'q") {
  const UnitQuat q = test::from_axis(Vec3(1, 0, 0), kPi / 2);
  const UnitQuat qp = test::from_axis(Vec3(0, 0, 1), kPi / 2);
  const Vec3 p(0, 1, 0);
  const Vec3 step = rotate(qp, rotate(q, p));  // x-rotation takes y to z; z-rotation keeps z
  const Vec3 once = rotate(product(qp, q), p);
  CHECK(glm::length(step - once) < kExact);
  CHECK(once.z == Approx(1));
}

TEST_CASE("lecture, Matrices and Quaternions: the matrix formula is the column-vector form") {
  std::mt19937_64 rng(29);
  for (int n = 0; n < 50; ++n) {
    const UnitQuat q = test::random_quat(rng);
    const Mat3 m = quat_to_mat(q);
    const Vec3 v(0.3, -1.2, 2.0);
    CHECK(glm::length(m * v - rotate(q, v)) < 1e-14);  // p' = M p
  }
}

TEST_CASE("lecture, Matrices and Quaternions: trace(M) = 4w^2, x = (m32 - m23)/4w where w is large") {
  const UnitQuat q = test::from_axis(glm::normalize(Vec3(1, 2, 2)), 1.0);
  const Mat3 m = quat_to_mat(q);
  const double trace4 = element(m, 0, 0) + element(m, 1, 1) + element(m, 2, 2) + 1;  // 4x4 trace
  CHECK(trace4 == Approx(4 * q->w * q->w));
  const double w = std::sqrt(trace4) / 2;
  CHECK((element(m, 2, 1) - element(m, 1, 2)) / (4 * w) == Approx(q->x));
  CHECK((element(m, 0, 2) - element(m, 2, 0)) / (4 * w) == Approx(q->y));
  CHECK((element(m, 1, 0) - element(m, 0, 1)) / (4 * w) == Approx(q->z));
  check_quat(mat_to_quat(m), q->w, q->x, q->y, q->z, kExact);
}

TEST_CASE("lecture, Matrices and Quaternions: the trace path fails at 180 degrees, Shepperd's does not") {
  const Mat3 m = test::rows(-1, 0, 0, 0, 1, 0, 0, 0, -1);  // 180 degrees about y: trace4 = 0
  CHECK(element(m, 0, 0) + element(m, 1, 1) + element(m, 2, 2) + 1 == 0);
  check_quat(canonical(mat_to_quat(m)), 0, 0, 1, 0, 0);
}

TEST_CASE("lecture, Euler Angles: R(45, 45, 45) = Rz Ry Rx as a quaternion") {
  const Quat q = euler_to_quat(kXYZ, Vec3(45, 45, 45), AngleUnit::degrees);
  check_quat(q, 0.8446231986207332, 0.1913417161825449, 0.46193976625564337, 0.1913417161825449,
             kExact);
}

TEST_CASE("lecture, Euler Angles: R(45, 45, 45) as a matrix acting on column vectors") {
  const Mat3 m = quat_to_mat(euler_to_quat(kXYZ, Vec3(45, 45, 45), AngleUnit::degrees));
  const Mat3 expected = test::rows(0.5, -0.146446609406726, 0.853553390593274,  //
                                   0.5, 0.853553390593274, -0.146446609406726,  //
                                   -0.707106781186548, 0.5, 0.5);
  CHECK(test::mat_gap(m, expected) < 1e-14);  // the reference has 15 digits
}

TEST_CASE("lecture, Euler Angles: the printed 4x4 R(theta) is the row-vector form, P' = P R") {
  Convention rv;
  rv.row_vectors = true;
  rv.homogeneous = true;
  std::vector<double> out;
  Notes notes;
  encode(Rep::mat, decode(Rep::euler, std::vector<double>{45, 45, 45}, rv, notes), rv, out, notes);
  // First row cy cz, cy sz, -sy, as printed on the slide.
  const double expected[16] = {0.5, 0.5, -0.707106781186548, 0,
                               -0.146446609406726, 0.853553390593274, 0.5, 0,
                               0.853553390593274, -0.146446609406726, 0.5, 0,
                               0, 0, 0, 1};
  REQUIRE(out.size() == 16);
  for (std::size_t n = 0; n < 16; ++n) CHECK(out[n] == Approx(expected[n]).margin(1e-14));
}

TEST_CASE("lecture, airplane: glRotatef x, y, z by 45 is M = Rx Ry Rz = intrinsic XYZ") {
  const UnitQuat q = euler_to_quat(kIntrinsicXYZ, Vec3(45, 45, 45), AngleUnit::degrees);
  check_quat(q, 0.7325378163287418, 0.46193976625564337, 0.1913417161825449,
             0.46193976625564337, kExact);
  const Mat3 expected = test::rows(0.5, -0.5, 0.707106781186548,  //
                                   0.853553390593274, 0.146446609406726, -0.5,  //
                                   0.146446609406726, 0.853553390593274, 0.5);
  CHECK(test::mat_gap(quat_to_mat(q), expected) < 1e-14);
  CHECK(test::mat_gap(quat_to_mat(q), test::elementary(0, kPi / 4) * test::elementary(1, kPi / 4) *
                                          test::elementary(2, kPi / 4)) < 1e-15);
}

TEST_CASE("lecture, airplane printout: the printed quaternion's matrix is the printed matrix, to 0.03") {
  // "Quaternion = -0.46, -0.21, -0.41, 0.75" is x y z w; by the lecture's formula it gives
  // rows [0.5697, 0.8194, 0.0631], ... (LECTURE.md), within 0.03 of the printed rows.
  Convention sl;
  sl.scalar_last = true;
  Notes notes;
  const UnitQuat q = decode(Rep::quat, std::vector<double>{-0.46, -0.21, -0.41, 0.75}, sl, notes);
  const Mat3 m = quat_to_mat(q);
  const Mat3 formula = test::rows(0.5697, 0.8194, 0.0631, -0.4277, 0.2301, 0.8742,  //
                                  0.7018, -0.525, 0.4815);
  const Mat3 printed = test::rows(0.55, 0.82, 0.06, -0.43, 0.22, 0.87, 0.71, -0.51, 0.48);
  CHECK(test::mat_gap(m, formula) < 1e-4);  // the reference rows have 4 digits
  CHECK(test::mat_gap(m, printed) < 0.03);
}

TEST_CASE("lecture, airplane printout: the printed matrix gives back the printed quaternion, to 0.01") {
  // Two-decimal entries are 0.02 off orthogonal: decoding projects to the nearest rotation.
  Convention sl;
  sl.scalar_last = true;
  Notes notes;
  const Quat q = decode(Rep::mat,
                        std::vector<double>{0.55, 0.82, 0.06, -0.43, 0.22, 0.87, 0.71, -0.51, 0.48},
                        sl, notes);
  CHECK(notes.projected());
  const Quat expected(0.7515, -0.4612, -0.2161, -0.4194);  // LECTURE.md, x y z w
  CHECK(test::quat_gap(q, expected) < 0.01);
  CHECK(test::quat_gap(q, Quat(0.75, -0.46, -0.21, -0.41)) < 0.01);
}

TEST_CASE("lecture, airplane printout: inverse quaternion and column-major layout of M") {
  // The demo was not exactly at 45/45/45, so the print is only near M's values: the vector
  // part has the sign of M's inverse (conjugate), and the printed rows are M's columns
  // (OpenGL's column-major memory). Checked at 0.1, the size of the demo's offset.
  const UnitQuat m = euler_to_quat(kIntrinsicXYZ, Vec3(45, 45, 45), AngleUnit::degrees);
  const Quat inv = conjugate(m);
  check_quat(inv, 0.7325378163287418, -0.46193976625564337, -0.1913417161825449,
             -0.46193976625564337, kExact);
  CHECK(test::quat_gap(inv, Quat(0.75, -0.46, -0.21, -0.41)) < 0.06);
  CHECK(test::quat_gap(m, Quat(0.75, -0.46, -0.21, -0.41)) > 0.3);  // M itself does not match
  const Mat3 printed = test::rows(0.55, 0.82, 0.06, -0.43, 0.22, 0.87, 0.71, -0.51, 0.48);
  CHECK(test::mat_gap(glm::transpose(quat_to_mat(m)), printed) < 0.1);
  CHECK(test::mat_gap(quat_to_mat(m), printed) > 0.5);
}

TEST_CASE("lecture, Pitch Yaw Roll: axis (1,0,0), (0,1,0), (0,0,1) by +-pi/4") {
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      Vec3 u(0.0);
      u[axis] = 1;
      const Quat q = axis_angle_to_quat(u, sign * 0.7853981633974483, AngleUnit::radians);
      CHECK(q.w == Approx(0.9238795325112867).margin(kExact));
      CHECK(q[axis] == Approx(sign * 0.3826834323650898).margin(kExact));
      CHECK(q[(axis + 1) % 3] == 0);
      // The slide prints six decimals: 0.382683 and 0.923880.
      CHECK(std::abs(q[axis]) == Approx(0.382683).margin(5e-7));
    }
  }
  const Quat d = axis_angle_to_quat(Vec3(1, 0, 0), 45, AngleUnit::degrees);
  CHECK(d.w == 0.9238795325112867);
  CHECK(d.x == 0.3826834323650898);
}

TEST_CASE("lecture, Smooth Interpolation: slerp from (0,0,0) to (90,90,0) at t = 0.5") {
  const UnitQuat a = euler_to_quat(kXYZ, Vec3(0, 0, 0), AngleUnit::degrees);
  const UnitQuat b = euler_to_quat(kXYZ, Vec3(90, 90, 0), AngleUnit::degrees);
  check_quat(slerp(a, b, 0.5), 0.8660254037844387, 0.28867513459481287, 0.28867513459481287,
             -0.2886751345948128, kExact);
}

TEST_CASE("lecture, Smooth Interpolation: interpolated angles (45,45,0) are 19.47 degrees from slerp") {
  const UnitQuat e = euler_to_quat(kXYZ, Vec3(45, 45, 0), AngleUnit::degrees);
  check_quat(e, 0.8535533905932737, 0.3535533905932738, 0.3535533905932738,
             -0.14644660940672624, kExact);
  const UnitQuat s = slerp(euler_to_quat(kXYZ, Vec3(0, 0, 0), AngleUnit::degrees),
                           euler_to_quat(kXYZ, Vec3(90, 90, 0), AngleUnit::degrees), 0.5);
  CHECK(angle_between(e, s) * 180 / kPi == Approx(19.47).margin(0.005));
}
