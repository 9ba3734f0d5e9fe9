// Poses (--pose): a rotation with a translation, p' = R p + t. Expected values are
// matrices multiplied by hand here, never the code under test.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "support/close.hpp"
#include "support/process.hpp"

using orient::test::check_close;
using orient::test::has;
using orient::test::numbers;
using orient::test::run_orient;
using orient::test::words;

namespace {

// Rz(90) with t = (1, 2, 3): H = [[0,-1,0,1],[1,0,0,2],[0,0,1,3],[0,0,0,1]].
const std::string kRz90T123 = "1 2 3 0.7071067811865476 0 0 0.7071067811865476";
constexpr double kPiOver16 = 0.19634954084936207;  // 11.25 degrees

}  // namespace

TEST_CASE("poses: a KITTI line becomes a TUM line, the translation the same doubles") {
  CHECK(run_orient(words("mat2quat --pose --scalar-last 1 0 0 1.5 0 1 0 -2.25 0 0 1 3e-7")).out ==
        "1.5 -2.25 3e-07 0 0 0 1\n");
  // Rz(90), t = (10.1, 20.2, 30.3): w = z = sqrt(1/2).
  const auto got = numbers(run_orient(words("mat2quat --pose --scalar-last 0 -1 0 10.1 1 0 0 20.2 0 0 1 30.3")).out);
  REQUIRE(got.size() == 7);
  CHECK(got[0] == 10.1);
  CHECK(got[1] == 20.2);
  CHECK(got[2] == 30.3);
  check_close({got[3], got[4], got[5], got[6]}, {0, 0, std::sqrt(0.5), std::sqrt(0.5)}, 1e-15);
}

TEST_CASE("poses: KITTI to TUM to KITTI, at 1e-12, for turns about every axis") {
  std::string kitti;
  std::vector<double> want;
  for (int k = 0; k < 24; ++k) {
    const double a = 0.37 * k - 4, c = std::cos(a), s = std::sin(a);
    const double t[3] = {k * 1.25 - 7, 1e6 / (k + 1), -0.001 * k};
    // Rx, Ry or Rz by a, written out: rows of [R|t].
    double r[9];
    if (k % 3 == 0) {
      const double m[9] = {1, 0, 0, 0, c, -s, 0, s, c};
      std::copy(m, m + 9, r);
    } else if (k % 3 == 1) {
      const double m[9] = {c, 0, s, 0, 1, 0, -s, 0, c};
      std::copy(m, m + 9, r);
    } else {
      const double m[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
      std::copy(m, m + 9, r);
    }
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 4; ++col) {
        const double v = col == 3 ? t[row] : r[row * 3 + col];
        want.push_back(v);
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g ", v);
        kitti += buf;
      }
    }
    kitti.back() = '\n';
  }
  const auto tum = run_orient(words("mat2quat --pose --scalar-last --format text"), kitti);
  REQUIRE(tum.status == 0);
  const auto back = run_orient(words("quat2mat --pose --scalar-last --format text"), tum.out);
  REQUIRE(back.status == 0);
  const std::vector<double> got = numbers(back.out);
  REQUIRE(got.size() == want.size());
  for (std::size_t n = 0; n < got.size(); ++n) {
    if (n % 4 == 3) {
      CHECK(got[n] == want[n]);  // a translation no command changes: the same double
    } else {
      CHECK(std::abs(got[n] - want[n]) <= 1e-12);
    }
  }
}

TEST_CASE("poses: the translation moves with the matrix layout") {
  CHECK(numbers(run_orient(words("quat2mat --pose " + kRz90T123)).out) ==
        std::vector<double>{0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3});
  CHECK(numbers(run_orient(words("quat2mat --pose --4x4 " + kRz90T123)).out) ==
        std::vector<double>{0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1});
  // Column by column: the columns of [R|t], t last.
  CHECK(numbers(run_orient(words("quat2mat --pose --column-major " + kRz90T123)).out) ==
        std::vector<double>{0, 1, 0, -1, 0, 0, 0, 0, 1, 1, 2, 3});
  // For row vectors the transpose, [R^T; t] (4x3), row by row; 4x4 with t in the last row.
  CHECK(numbers(run_orient(words("quat2mat --pose --row-vectors " + kRz90T123)).out) ==
        std::vector<double>{0, 1, 0, -1, 0, 0, 0, 0, 1, 1, 2, 3});
  CHECK(numbers(run_orient(words("quat2mat --pose --row-vectors --4x4 " + kRz90T123)).out) ==
        std::vector<double>{0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1});
  // And read back in every layout.
  for (const char* layout : {"", "--column-major", "--row-vectors", "--row-vectors --column-major", "--4x4"}) {
    const std::string flags = std::string("--pose ") + layout + " ";
    const auto m = run_orient(words("quat2mat " + flags + kRz90T123));
    check_close(numbers(run_orient(words("mat2quat " + flags + m.out)).out),
                {1, 2, 3, std::sqrt(0.5), 0, 0, std::sqrt(0.5)});
  }
}

TEST_CASE("poses: field names") {
  CHECK(run_orient(words("quat2mat --pose"), "tx,ty,tz,w,x,y,z\n1,2,3,1,0,0,0\n").out ==
        "m11,m12,m13,m14,m21,m22,m23,m24,m31,m32,m33,m34\n1,0,0,1,0,1,0,2,0,0,1,3\n");
  CHECK(run_orient(words("quat2mat --pose --row-vectors"), "tx,ty,tz,w,x,y,z\n1,2,3,1,0,0,0\n").out ==
        "m11,m12,m13,m21,m22,m23,m31,m32,m33,m41,m42,m43\n1,0,0,0,1,0,0,0,1,1,2,3\n");
  // TUM's names: tx ty tz qx qy qz qw.
  CHECK(run_orient(words("quat2euler --pose --scalar-last"), "tx,ty,tz,qx,qy,qz,qw\n1,2,3,0,0,0,1\n").out ==
        "tx,ty,tz,alpha,beta,gamma\n1,2,3,0,0,0\n");
  CHECK(run_orient(words("quat2axis --pose --output-format jsonl 1 2 3 1 0 0 0")).out == "[1,2,3,1,0,0,0]\n");
}

TEST_CASE("poses: compose, inverse and rotate, multiplied out by hand") {
  // T1 = (Rz90, (1,0,0)), T2 = (I, (1,0,0)): T1 T2 = (Rz90, Rz90 (1,0,0) + (1,0,0)) = (Rz90, (1,1,0)).
  check_close(numbers(run_orient(words("compose --pose 1 0 0 0.7071067811865476 0 0 0.7071067811865476  1 0 0 1 0 0 0")).out),
              {1, 1, 0, std::sqrt(0.5), 0, 0, std::sqrt(0.5)});
  // T2 T1 = (Rz90, (1,0,0) + (1,0,0)) = (Rz90, (2,0,0)).
  check_close(numbers(run_orient(words("compose --pose 1 0 0 1 0 0 0  1 0 0 0.7071067811865476 0 0 0.7071067811865476")).out),
              {2, 0, 0, std::sqrt(0.5), 0, 0, std::sqrt(0.5)});
  // (Rz90, (1,2,3))^-1 = (Rz(-90), -Rz(-90) (1,2,3)) = (Rz(-90), -(2,-1,3)) = (Rz(-90), (-2,1,-3)).
  check_close(numbers(run_orient(words("inverse --pose " + kRz90T123)).out),
              {-2, 1, -3, std::sqrt(0.5), 0, 0, -std::sqrt(0.5)});
  check_close(numbers(run_orient(words("inverse --from mat --pose 0 -1 0 1  1 0 0 2  0 0 1 3")).out),
              {0, 1, 0, -2, -1, 0, 0, 1, 0, 0, 1, -3}, 1e-15);
  // Without --pose, the plain inverse.
  check_close(numbers(run_orient(words("inverse 0.7071067811865476 0 0 0.7071067811865476")).out),
              {std::sqrt(0.5), 0, 0, -std::sqrt(0.5)});
  // p' = R p + t: Rz90 (1,0,0) + (1,2,3) = (1,3,3).
  check_close(numbers(run_orient(words("rotate --pose " + kRz90T123 + "  1 0 0")).out), {1, 3, 3});
}

TEST_CASE("poses: inverse times pose is the identity, composition is associative") {
  const std::string a = "0.3 -1.2 5 0.5 0.5 0.5 0.5", b = "-2 0.25 1 0.9 0.1 -0.3 0.2", c = "7 8 -9 0.1 0.2 0.3 0.9";
  const auto inv = run_orient(words("inverse --pose " + a));
  check_close(numbers(run_orient(words("compose --pose --canonical " + a + " " + inv.out)).out), {0, 0, 0, 1, 0, 0, 0});
  const auto ab = run_orient(words("compose --pose " + a + " " + b));
  const auto bc = run_orient(words("compose --pose " + b + " " + c));
  check_close(numbers(run_orient(words("compose --pose --canonical " + ab.out + " " + c)).out),
              numbers(run_orient(words("compose --pose --canonical " + a + " " + bc.out)).out));
}

TEST_CASE("poses: frames move the translation as a point") {
  // Unity RUF to Blender RFU: (x, y, z) -> (x, z, y), exactly.
  CHECK(run_orient(words("convert --from quat --to quat --pose --frame RUF --to-frame RFU 1.1 2.2 3.3 1 0 0 0")).out ==
        "1.1 3.3 2.2 1 0 0 0\n");
}

TEST_CASE("poses: bad input is named") {
  const auto scaled = run_orient(words("mat2quat --pose 2 0 0 0 0 2 0 0 0 0 2 0"));
  CHECK(scaled.status == 3);
  CHECK(has(scaled.err, "uniform scale of 2"));
  const auto row = run_orient(words("mat2quat --pose 1 0 0 0 0 1 0 0 0 0 1 0 0 0.5 0 1"));
  CHECK(row.status == 3);
  CHECK(has(row.err, "value 14: 4x4 pose: the last row must be 0 0 0 1, but m42 is 0.5"));
  const auto plain = run_orient(words("mat2quat 1 0 0 5 0 1 0 0 0 0 1 0 0 0 0 1"));
  CHECK(plain.status == 3);
  CHECK(has(plain.err, "m14 is 5, expected 0 (a translation: --pose reads"));
  // Row vectors: the translation is the last row, m41 as written (value 13).
  const auto rows = run_orient(words("mat2quat --row-vectors 1 0 0 0 0 1 0 0 0 0 1 0 5 0 0 1"));
  CHECK(rows.status == 3);
  CHECK(has(rows.err, "value 13: 4x4 matrix is not a pure rotation: m41 is 5, expected 0"));
  const auto count = run_orient(words("quat2mat --pose"), "1,0,0,0\n");
  CHECK(count.status == 3);
  CHECK(has(count.err, "stdin:1:1: expected tx ty tz, then 4 values (w x y z), found 4 values"));
}

TEST_CASE("poses: interp moves the translation with the rotation") {
  // Linear for slerp: a quarter of the way from (0,0,0) to (2,4,6); the rotation a quarter
  // of the way from the identity to Rz(90) is Rz(22.5): (cos 11.25, 0, 0, sin 11.25).
  const auto q = numbers(run_orient(words("interp --pose 0 0 0 1 0 0 0  2 4 6 0.7071067811865476 0 0 0.7071067811865476 --at 0.25")).out);
  check_close(q, {0.25, 0.5, 1, 1.5, std::cos(kPiOver16), 0, 0, std::sin(kPiOver16)}, 1e-15);
  // At the keyframes, the translations given, as the same doubles.
  CHECK(run_orient(words("interp --pose --at 0,1 0.1 0.2 0.3 1 0 0 0  2.5 4.5 6.5 1 0 0 0")).out ==
        "0 0.1 0.2 0.3 1 0 0 0\n1 2.5 4.5 6.5 1 0 0 0\n");
}

TEST_CASE("poses: interp squad's translation is a C1 cubic that keeps a parabola") {
  // Keyframes on p(t) = (t^2, 2t, 0) at uneven times 0, 1, 3, 4. Each interior tangent is
  // the slope of the parabola through a keyframe and its neighbours, exact for p, so the
  // interior segment 1..3 is p itself: p(2) = (4, 4, 0), p(2.5) = (6.25, 5, 0).
  const std::string keys = "0,0,0,0,1,0,0,0\n1,1,2,0,1,0,0,0\n3,9,6,0,1,0,0,0\n4,16,8,0,1,0,0,0\n";
  const auto r = run_orient(words("interp --pose --method squad --format csv --at 1,2,2.5,3"), keys);
  REQUIRE(r.status == 0);
  check_close(numbers(r.out), {1, 1, 2, 0, 1, 0, 0, 0, 2, 4, 4, 0, 1, 0, 0, 0, 2.5, 6.25, 5, 0, 1, 0, 0, 0,
                               3, 9, 6, 0, 1, 0, 0, 0});
  // C1 at the keyframe t = 3, between two segments that are not both the parabola: the
  // slopes just before and just after agree (one-sided differences over 1e-6).
  const auto near = numbers(run_orient(words("interp --pose --method squad --format csv --at 2.999999,3,3.000001"), keys).out);
  REQUIRE(near.size() == 24);
  const double left = (near[9] - near[1]) / 1e-6, right = (near[17] - near[9]) / 1e-6;
  CHECK(std::abs(left - 6) < 1e-4);  // p'(3) = 6
  CHECK(std::abs(right - 6) < 1e-4);
}

TEST_CASE("poses: check compares rotations in degrees and translations by distance") {
  // (1.0004, 2, 3) is 0.0004 from (1, 2, 3): within the default 0.002.
  const auto near = run_orient(words("check --pose 1 2 3 1 0 0 0  1.0004 2 3 1 0 0 0"));
  CHECK(near.status == 0);
  CHECK(near.out == "same pose: 0.0000 degrees and 0.0004 apart (tolerances 0.1500 degrees, 0.0020)\n");
  const auto far = run_orient(words("check --pose 1 2 3 1 0 0 0  1.1 2 3 1 0 0 0"));
  CHECK(far.status == 1);
  CHECK(has(far.out, "the rotations agree; the translations differ"));
  CHECK(run_orient(words("check --pose --distance-tolerance 0.2 1 2 3 1 0 0 0  1.1 2 3 1 0 0 0")).status == 0);
  // (Rz90, (1,2,3))^-1 = (Rz(-90), (-2,1,-3)), worked out in "compose, inverse and rotate".
  const auto inv = run_orient(words("check --pose " + kRz90T123 + "  -2 1 -3 0.7071067811865476 0 0 -0.7071067811865476"));
  CHECK(inv.status == 1);
  CHECK(has(inv.out, "likely mistake: the inverse pose, (R^T, -R^T t)"));
  // A KITTI line against its TUM-order answer, rounded to 4 decimals.
  CHECK(run_orient(words("check --pose --from mat --given quat --scalar-last 0 -1 0 1 1 0 0 2 0 0 1 3  1 2 3 0 0 0.7071 0.7071")).status == 0);
  // In a stream: degrees, distance, same.
  const auto stream = run_orient(words("check --pose --format csv"), "1,2,3,1,0,0,0,1,2,3.5,1,0,0,0\n");
  CHECK(stream.status == 1);
  CHECK(stream.out == "0,0.5,0\n");
}

TEST_CASE("poses: identify reads both sides' translations under each interpretation") {
  // (Rz90, (1,2,3)) listed column by column: the columns of [R|t] are (0,1,0), (-1,0,0),
  // (0,0,1) and t.
  const auto columns = run_orient(words("identify --pose --from mat --given quat 0 1 0 -1 0 0 0 0 1 1 2 3  1 2 3 0.7071 0 0 0.7071"));
  CHECK(columns.status == 0);
  CHECK(columns.out ==
        "interpretations that reproduce the answer within 0.1500 degrees and 0.0020, best first:\n"
        "--row-vectors (or --column-major): 0.0000 degrees and 0.0000 apart\n");
  // The inverse pose, (Rz(-90), (-2,1,-3)).
  CHECK(has(run_orient(words("identify --pose " + kRz90T123 + "  -2 1 -3 0.7071067811865476 0 0 -0.7071067811865476")).out,
            "(the default conventions), and the answer is the inverse pose: 0.0000 degrees and 0.0000 apart"));
  const auto far = run_orient(words("identify --pose 1 2 3 1 0 0 0  5 5 5 1 0 0 0"));
  CHECK(far.status == 1);
  CHECK(has(far.out, "closest: (the default conventions): 0.0000 degrees and 5.3852 apart"));  // |(4,3,2)|
}

TEST_CASE("poses: --to all writes the translation, then every representation") {
  CHECK(run_orient(words("convert --pose --to all --output-format jsonl 1 2 3 1 0 0 0")).out ==
        "{\"translation\":[1,2,3],\"quat\":[1,0,0,0],\"mat\":[[1,0,0],[0,1,0],[0,0,1]],\"euler\":[0,0,0],"
        "\"axis\":[1,0,0,0],\"rotvec\":[0,0,0],\"mrp\":[0,0,0]}\n");
  const auto csv = run_orient(words("convert --pose --to all --4x4 --output-format csv 1 2 3 1 0 0 0"));
  CHECK(csv.out.rfind("tx,ty,tz,w,x,y,z,m11,", 0) == 0);
  CHECK(numbers(csv.out.substr(csv.out.find('\n') + 1)).size() == 36);  // 3 + 4 + 16 + 3 + 4 + 3 + 3
  CHECK(has(run_orient(words("convert --pose --to all 1 2 3 1 0 0 0")).out, "translation (tx ty tz): 1 2 3\n"));
}

TEST_CASE("poses: explain says where the translation goes, then explains the rotation") {
  const auto r = run_orient(words("explain mat2quat --pose 0 -1 0 1 1 0 0 2 0 0 1 3"));
  CHECK(r.status == 0);
  CHECK(r.out.rfind("pose p' = R p + t: the translation t = (1, 2, 3), then the rotation R:\n", 0) == 0);
  CHECK(has(r.out, "z = (m21 - m12)/4w = (1 - (-1))/2.828427 = 0.707107\n"));
  // The steps end with what the command writes: its own line.
  CHECK(has(r.out, "\nwith the translation t = (1, 2, 3), as the pose's values:\n1 2 3 0.7071067811865476 0 0 0.7071067811865475\n"));
  CHECK(r.out.substr(r.out.rfind('\n', r.out.size() - 2) + 1) ==
        run_orient(words("mat2quat --pose 0 -1 0 1 1 0 0 2 0 0 1 3")).out);
  // rotate --pose: the rotation, the point rotated, then t added.
  const auto p = run_orient(words("explain rotate --pose 1 2 3 0.7071067811865476 0 0 0.7071067811865476 1 0 0"));
  CHECK(p.status == 0);
  CHECK(has(p.out, "v' = (0, 1, 0), plus t = (1, 2, 3): (1, 3, 3)\n1 3 3\n"));
}
