// Animation streams (issue 12): continuity, exact times, keyframes as tools write them.
// Expected values are derived by hand in each case.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "support/process.hpp"

using orient::test::has;
using orient::test::numbers;
using orient::test::run_orient;
using orient::test::words;

TEST_CASE("continuous: quaternions keep the sign nearest the previous one") {
  // (0.6, 0.8, 0, 0) then (-0.8, -0.6, 0, 0): their dot is -0.96, so the second is negated.
  CHECK(run_orient(words("convert --continuous --format csv"), "0.6,0.8,0,0\n-0.8,-0.6,0,0\n").out ==
        "0.6,0.8,0,0\n0.8,0.6,0,0\n");
  // Without the flag, as computed.
  CHECK(run_orient(words("convert --format csv"), "0.6,0.8,0,0\n-0.8,-0.6,0,0\n").out ==
        "0.6,0.8,0,0\n-0.8,-0.6,0,0\n");
  // interp's keyframes are written as given, and continuously with the flag: the same
  // rotation twice, with opposite signs.
  CHECK(run_orient(words("interp --continuous --at 0,1"), "t,w,x,y,z\n0,1,0,0,0\n1,-1,0,0,0\n").out ==
        "t,w,x,y,z\n0,1,0,0,0\n1,1,0,0,0\n");
  CHECK(run_orient(words("convert --continuous --canonical 1 0 0 0")).status == 2);
}

TEST_CASE("continuous: Euler angles by whole turns and the second solution") {
  // A turn about z through 180 degrees: 170, then -170 read as 190, -150 as 210; 160 is
  // nearer 210 as it is (50 degrees) than as 520.
  CHECK(run_orient(words("convert --from euler --to euler --continuous --format csv"),
                   "0,0,170\n0,0,-170\n0,0,-150\n0,0,160\n").out == "0,0,170\n0,0,190\n0,0,210\n0,0,160\n");
  // Ry(95) in xyz is written (180, 85, 180); after (0, 85, 0) its second solution
  // (180 + 180, 180 - 85, 180 + 180), less two whole turns, is (0, 95, 0): 10 degrees away.
  const std::string ry = "0,85,0\n0,95,0\n";
  const auto quats = run_orient(words("euler2quat --format csv"), ry);
  CHECK(run_orient(words("quat2euler --format csv"), quats.out).out == "0,85,0\n180,85,180\n");
  CHECK(run_orient(words("quat2euler --continuous --format csv"), quats.out).out == "0,85,0\n0,95,0\n");
  // A proper sequence: the second solution of (a, b, c) is (a + 180, -b, c + 180). zxz
  // (100, -4, -90) is written (-80, 4, 90), its middle angle in [0, 180]; after (100, 5,
  // -90) the second solution (100, -4, 270), less a whole turn in the third, is nearer.
  const auto proper = run_orient(words("euler2quat --order zxz --format csv"), "100,5,-90\n100,-4,-90\n");
  const auto plain = numbers(run_orient(words("quat2euler --order zxz --format csv"), proper.out).out);
  REQUIRE(plain.size() == 6);
  CHECK(std::abs(plain[3] - (-80)) < 1e-9);  // 280 in (-180, 180]
  CHECK(std::abs(plain[4] - 4) < 1e-9);
  CHECK(std::abs(plain[5] - 90) < 1e-9);
  const auto cont = numbers(run_orient(words("quat2euler --order zxz --continuous --format csv"), proper.out).out);
  REQUIRE(cont.size() == 6);
  CHECK(std::abs(cont[3] - 100) < 1e-9);
  CHECK(std::abs(cont[4] - (-4)) < 1e-9);
  CHECK(std::abs(cont[5] - (-90)) < 1e-9);
}

TEST_CASE("continuous: each --columns group on its own, and --to all, and poses") {
  CHECK(run_orient(words("convert --continuous --columns 1-4 --columns 5-8 --format csv"),
                   "1,0,0,0,0.6,0.8,0,0\n-1,0,0,0,0.8,0.6,0,0\n").out ==
        "1,0,0,0,0.6,0.8,0,0\n1,0,0,0,0.8,0.6,0,0\n");
  CHECK(run_orient(words("convert --continuous --pose --format csv"), "5,6,7,0.6,0.8,0,0\n5,6,7,-0.8,-0.6,0,0\n").out ==
        "5,6,7,0.6,0.8,0,0\n5,6,7,0.8,0.6,0,0\n");
  const auto all = run_orient(words("convert --from euler --to all --continuous --output-format csv"), "0,0,170\n0,0,-170\n");
  const auto v = numbers(all.out.substr(all.out.find('\n') + 1));
  REQUIRE(v.size() == 52);  // two records of 26: 4 + 9 + 3 + 4 + 3 + 3
  CHECK(v[26 + 15] == 190);  // the Euler part's gamma: after w x y z (4) and the matrix (9)
  CHECK(v[26] * v[0] + v[26 + 3] * v[3] > 0);  // the quaternion part kept its sign
}

namespace {
const std::string kTwoKeys = "t,w,x,y,z\n0,1,0,0,0\n1,0,0,0,1\n";

std::string times_of(const std::string& csv) {  // the first column after the header
  std::string out;
  std::size_t at = csv.find('\n') + 1;
  while (at < csv.size()) {
    const std::size_t comma = csv.find(',', at), eol = csv.find('\n', at);
    out += csv.substr(at, comma - at) + " ";
    at = eol + 1;
  }
  return out;
}
}  // namespace

TEST_CASE("times: grid samples are start + k dt rounded once, never accumulated") {
  // 0.1 * 3 accumulated is 0.30000000000000004; the grid writes 0.3.
  CHECK(times_of(run_orient(words("interp --dt 0.1"), kTwoKeys).out) == "0 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1 ");
  // --fps 30: frame 3 is 1/10, frame 30 the last keyframe.
  const std::string fps = times_of(run_orient(words("interp --fps 30"), kTwoKeys).out);
  CHECK(has(fps, " 0.1 "));
  CHECK(has(fps, " 0.03333333333333333 "));  // the double nearest 1/30
  CHECK(has(fps, " 0.9666666666666667 1 "));
  // A fraction is the same grid.
  CHECK(run_orient(words("interp --dt 1/30"), kTwoKeys).out == run_orient(words("interp --fps 30"), kTwoKeys).out);
  CHECK(times_of(run_orient(words("interp --fps 30000/1001 --end 0.1"), kTwoKeys).out) ==
        "0 0.03336666666666667 0.06673333333333334 ");  // 1001/30000 = 0.0333666...: 3 steps pass --end 0.1
}

TEST_CASE("times: a short decimal dt is exact, the last keyframe takes the place of a rounded fraction's sample") {
  // 0.0333333 is 1/30 rounded (within 5e-8, and 30 is far below 10^(7/2)): the keyframe 1
  // lies on the 1/30 grid (sample 30), so it is written in place of 30 * 0.0333333, with a note.
  const auto r = run_orient(words("interp --dt 0.0333333"), kTwoKeys);
  CHECK(has(times_of(r.out), " 0.9666657 1 "));
  CHECK(has(r.err, "orient: note: --dt 0.0333333 is 1/30 rounded: the last keyframe, 1, is written in place of "
                   "the grid's sample 0.999999; --fps 30 says 1/30 exactly"));
  // 0.3 is exact: 0, 0.3, 0.6, 0.9 and nothing else (as --dt 3/10).
  CHECK(times_of(run_orient(words("interp --dt 0.3"), kTwoKeys).out) == "0 0.3 0.6 0.9 ");
  CHECK(times_of(run_orient(words("interp --dt 3/10"), kTwoKeys).out) == "0 0.3 0.6 0.9 ");
}

TEST_CASE("times: --start and --end set one grid for every channel") {
  CHECK(times_of(run_orient(words("interp --fps 10 --start 0.5"), kTwoKeys).out) == "0.5 0.6 0.7 0.8 0.9 1 ");
  CHECK(times_of(run_orient(words("interp --fps 4 --start -0.5 --end 1.5 --extrapolate"), kTwoKeys).out) ==
        "-0.5 -0.25 0 0.25 0.5 0.75 1 1.25 1.5 ");
  const auto outside = run_orient(words("interp --fps 10 --end 2"), kTwoKeys);
  CHECK(outside.status == 3);
  CHECK(has(outside.err, "time 1.1 is outside the keyframes, 0 to 1"));
  CHECK(run_orient(words("interp --start 0 --at 0.5"), kTwoKeys).status == 2);
  CHECK(run_orient(words("interp --fps 10 --start 1 --end 0"), kTwoKeys).status == 2);
}

TEST_CASE("times: --at in the order given, decimals or fractions") {
  CHECK(times_of(run_orient(words("interp --at 1/3,0.5,2/3"), kTwoKeys).out) ==
        "0.3333333333333333 0.5 0.6666666666666666 ");
  const auto unsorted = run_orient(words("interp --at 0.5,0.25"), kTwoKeys);
  CHECK(unsorted.status == 2);
  CHECK(has(unsorted.err, "must not decrease: 0.25 after 0.5"));
  CHECK(run_orient(words("interp --at 1/0"), kTwoKeys).status == 2);
}

TEST_CASE("slerp: three.js's own slerp tests (test/unit/src/math/Quaternion.tests.js)") {
  // slerpTestSkeleton, with its tolerance Number.EPSILON; quaternions x y z w.
  constexpr double kEps = 2.220446049250313e-16, kD = 0.7071067811865476;  // Math.SQRT1_2
  auto close = [&](const std::vector<double>& got, std::vector<double> want) {
    REQUIRE(got.size() == 5);
    for (std::size_t k = 0; k < 4; ++k) CHECK(std::abs(got[k + 1] - want[k]) <= kEps);
  };
  // Two half turns 90 degrees apart in 4D (a.b = 0): "X/Z diagonal from axes".
  close(numbers(run_orient(words("interp --scalar-last 1 0 0 0  0 0 1 0 --at 0.5")).out), {kD, 0, kD, 0});
  // a.b = 0 again: "W-Unit from diagonals"; negating b here would give (0, 1, 0, 0).
  close(numbers(run_orient(words("interp --scalar-last 0 0.7071067811865476 0 0.7071067811865476  "
                                 "0 -0.7071067811865476 0 0.7071067811865476 --at 0.5")).out),
        {0, 0, 0, 1});
  const std::string a = "0.6753410084407496 0.4087830051091744 0.32856700410659473 0.5185120064806223";
  const std::string b = "0.6602792107657797 0.43647413932562285 0.35119011210236006 0.5001871596632682";
  const auto v = numbers(run_orient(words("interp --scalar-last " + a + "  " + b + " --at 0,0.25,0.5,0.75,1")).out);
  REQUIRE(v.size() == 25);
  const std::vector<double> qa = numbers(a), qb = numbers(b);
  auto dot = [&](std::size_t row, const std::vector<double>& q) {
    double d = 0;
    for (std::size_t k = 0; k < 4; ++k) d += v[row * 5 + 1 + k] * q[k];
    return d;
  };
  auto norm = [&](std::size_t row) { return std::sqrt(dot(row, {v[row * 5 + 1], v[row * 5 + 2], v[row * 5 + 3], v[row * 5 + 4]})); };
  CHECK(std::vector<double>(v.begin() + 1, v.begin() + 5) == qa);  // exactly A at 0
  CHECK(std::vector<double>(v.begin() + 21, v.end()) == qb);       // exactly B at 1
  CHECK(std::abs(dot(2, qa) - dot(2, qb)) <= kEps);                // symmetry at 0.5
  CHECK(std::abs(1 - norm(2)) <= kEps);
  CHECK(dot(1, qa) > dot(1, qb));
  CHECK(std::abs(1 - norm(1)) <= kEps);
  CHECK(dot(3, qa) < dot(3, qb));
  CHECK(std::abs(1 - norm(3)) <= kEps);
}

TEST_CASE("keyframes: interp reads the records convert reads") {
  // A nested member, written back nested, with the time first.
  CHECK(run_orient(words("interp --at 0.5"), "{\"t\":0,\"quat\":[1,0,0,0]}\n{\"t\":1,\"quat\":[0,0,0,1]}\n").out ==
        "{\"t\":0.5,\"quat\":[0.7071067811865476,0,0,0.7071067811865475]}\n");
  // timestamp, and the quaternion's qw qx qy qz family, written as it was read.
  CHECK(run_orient(words("interp --at 0.5"), "timestamp,qw,qx,qy,qz\n0,1,0,0,0\n1,0,0,0,1\n").out ==
        "timestamp,qw,qx,qy,qz\n0.5,0.7071067811865476,0,0,0.7071067811865475\n");
  // --time-column by name with --columns for the rotation, and by position.
  CHECK(run_orient(words("interp --at 0.5 --time-column stamp --columns w,x,y,z"),
                   "a,stamp,w,x,y,z\n9,0,1,0,0,0\n9,1,0,0,0,1\n").out ==
        "stamp,w,x,y,z\n0.5,0.7071067811865476,0,0,0.7071067811865475\n");
  CHECK(run_orient(words("interp --at 0.5 --time-column 5"), "1 0 0 0 0\n0 0 0 1 1\n").out ==
        "0.5 0.7071067811865476 0 0 0.7071067811865475\n");
}

TEST_CASE("keyframes: --method step holds each keyframe until the next") {
  CHECK(run_orient(words("interp --method step --dt 0.5"), "t,w,x,y,z\n0,1,0,0,0\n1,0,0,0,1\n2,0,1,0,0\n").out ==
        "t,w,x,y,z\n0,1,0,0,0\n0.5,1,0,0,0\n1,0,0,0,1\n1.5,0,0,0,1\n2,0,1,0,0\n");
  // Euler keyframes held as given.
  CHECK(run_orient(words("interp --from euler --method step --at 0.5"), "t,alpha,beta,gamma\n0,0,0,190\n1,0,0,350\n").out ==
        "t,alpha,beta,gamma\n0.5,0,0,190\n");
}

TEST_CASE("keyframes: Euler keyframes come out on their samples' branch, --method euler's samples are not wrapped") {
  // 190 to 350 about z: halfway 270, each keyframe as given (not -170 and -10).
  CHECK(run_orient(words("interp --from euler --method euler --steps 2"), "t,alpha,beta,gamma\n0,0,0,190\n1,0,0,350\n").out ==
        "t,alpha,beta,gamma\n0,0,0,190\n0.5,0,0,270\n1,0,0,350\n");
  // slerp goes through the rotation: its sample is written in the usual range (270 is -90),
  // and so are the keyframes, on the same branch (190 is -170, 350 is -10; issue 37).
  CHECK(run_orient(words("interp --from euler --steps 2"), "t,alpha,beta,gamma\n0,0,0,190\n1,0,0,350\n").out ==
        "t,alpha,beta,gamma\n0,0,0,-170\n0.5,0,0,-90\n1,0,0,-10\n");
}

TEST_CASE("keyframes: --lerp carries other fields along the rotation's curve") {
  // fov 40 to 60: a quarter of the way is 45; the note field is not written.
  CHECK(run_orient(words("interp --lerp fov --at 0.25"), "t,w,x,y,z,fov,note\n0,1,0,0,0,40,a\n1,0,0,0,1,60,b\n").out ==
        "t,w,x,y,z,fov\n0.25,0.9238795325112867,0,0,0.3826834323650898,45\n");
  CHECK(run_orient(words("interp --lerp fov --at 0.5"), "{\"t\":0,\"quat\":[1,0,0,0],\"fov\":40}\n{\"t\":1,\"quat\":[0,0,0,1],\"fov\":60}\n").out ==
        "{\"t\":0.5,\"quat\":[0.7071067811865476,0,0,0.7071067811865475],\"fov\":50}\n");
  // Under squad, the C1 cubic, which keeps a parabola on an interior segment: fov = t^2.
  CHECK(run_orient(words("interp --lerp fov --method squad --at 2"),
                   "t,w,x,y,z,fov\n0,1,0,0,0,0\n1,1,0,0,0,1\n3,1,0,0,0,9\n4,1,0,0,0,16\n").out ==
        "t,w,x,y,z,fov\n2,1,0,0,0,4\n");
  CHECK(run_orient(words("interp --lerp fov --at 0.5"), "0,1,0,0,0,40\n1,0,0,0,1,60\n").status == 3);
}

TEST_CASE("keyframes: --columns takes a member holding an array among numbers") {
  const std::string keys =
      "{\"time\":0,\"orientation\":[1,0,0,0],\"fov\":40,\"id\":\"a\"}\n"
      "{\"time\":2,\"orientation\":[0,0,0,1],\"fov\":60,\"id\":\"b\"}\n";
  // Halfway (t = 1) from the identity to a half turn about z: a quarter turn about z,
  // (sqrt 1/2, 0, 0, sqrt 1/2); fov halfway, 50. Written back as the keyframes were.
  const auto r = run_orient(words("interp --at 1 --columns time,orientation --lerp fov"), keys);
  REQUIRE(r.status == 0);
  CHECK(r.out.starts_with("{\"time\":1,\"orientation\":["));
  CHECK(has(r.out, "],\"fov\":50}\n"));
  const auto csv = run_orient(words("interp --at 1 --columns time,orientation --lerp fov --output-format csv"), keys);
  CHECK(csv.out.starts_with("time,w,x,y,z,fov\n"));
  const std::vector<double> v = numbers(csv.out.substr(csv.out.find('\n') + 1));
  REQUIRE(v.size() == 6);
  CHECK(v[0] == 1);
  CHECK(std::abs(v[1] - std::sqrt(0.5)) < 2e-16);
  CHECK(v[2] == 0);
  CHECK(v[3] == 0);
  CHECK(std::abs(v[4] - std::sqrt(0.5)) < 2e-16);
  CHECK(v[5] == 50);
  // The group without the time (--time-column) or without --lerp's field: the same.
  CHECK(run_orient(words("interp --at 1 --time-column time --columns orientation --lerp fov"), keys).out == r.out);
  CHECK(run_orient(words("interp --at 1 --columns time,orientation,fov --lerp fov"), keys).out == r.out);
  // Euler angles and a matrix (nested in its rows) in the array's place.
  CHECK(run_orient(words("interp --at 1 --columns time,orientation --to euler"), keys).out ==
        "{\"time\":1,\"orientation\":[0,0,90]}\n");
  CHECK(run_orient(words("interp --at 1 --columns time,orientation --to mat"), keys).out ==
        "{\"time\":1,\"orientation\":[[0,-1,0],[1,0,0],[0,0,1]]}\n");
  // Two arrays in one group are named.
  const auto two = run_orient(words("compose --columns a,b"), "{\"a\":[1,0,0,0],\"b\":[1,0,0,0]}\n");
  CHECK(two.status == 3);
  CHECK(has(two.err, "--columns group a,b: two members hold arrays; one group takes one"));
}
