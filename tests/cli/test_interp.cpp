// interp through the binary: closed forms, the lecture's example, keyframes, sampling
// counts, shortest arcs, invalid times.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "support/process.hpp"

using orient::test::has;
using orient::test::numbers;
using orient::test::run_orient;
using orient::test::words;

namespace {
std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n' ? 1 : 0;
  return n;
}
}  // namespace

TEST_CASE("interp: halfway from identity to 90 degrees about z is 45 degrees about z") {
  const auto r = run_orient(words("interp 1 0 0 0  0.7071067811865476 0 0 0.7071067811865476 --at 0.5"));
  REQUIRE(r.status == 0);
  const std::vector<double> v = numbers(r.out);
  REQUIRE(v.size() == 5);
  CHECK(v[0] == 0.5);
  CHECK(v[1] == Approx(std::cos(M_PI / 8)).margin(1e-15));
  CHECK(v[4] == Approx(std::sin(M_PI / 8)).margin(1e-15));
  CHECK(run_orient(words("interp --from axis --to axis 0 0 1 0  0 0 1 90 --at 0.5")).out.find(
            "0.5 0 0 1 45") == 0);
}

TEST_CASE("interp: the lecture's (0,0,0) to (90,90,0), slerp and the Euler method, 19.47 apart") {
  const auto s = run_orient(words("interp --from euler --to quat 0 0 0  90 90 0 --at 0.5"));
  const std::vector<double> q = numbers(s.out);
  REQUIRE(q.size() == 5);
  const double slerp[4] = {0.8660254037844387, 0.28867513459481287, 0.28867513459481287,
                           -0.2886751345948128};
  for (std::size_t n = 0; n < 4; ++n) CHECK(q[n + 1] == Approx(slerp[n]).margin(1e-15));
  const auto e = run_orient(words("interp --from euler --method euler 0 0 0  90 90 0 --at 0.5"));
  CHECK(e.out == "0.5 45 45 0\n");
  const auto eq = run_orient(words("interp --from euler --to quat --method euler 0 0 0  90 90 0 --at 0.5"));
  const std::vector<double> p = numbers(eq.out);
  const double lerp[4] = {0.8535533905932737, 0.3535533905932738, 0.3535533905932738,
                          -0.14644660940672624};
  for (std::size_t n = 0; n < 4; ++n) CHECK(p[n + 1] == Approx(lerp[n]).margin(1e-15));
  // The angle between the two: 2 acos |q . p|.
  const double dot = q[1] * p[1] + q[2] * p[2] + q[3] * p[3] + q[4] * p[4];
  CHECK(2 * std::acos(std::abs(dot)) * 180 / M_PI == Approx(19.47).margin(0.005));
}

TEST_CASE("interp: --steps N gives (K-1)N+1 records, each keyframe exactly once, exactly") {
  const std::string keys = "0 0.5 0.5 0.5 0.5\n1 0.1 0.7 0.7 0.1\n2.5 0 0 0 1\n4 0.6 0 0.8 0\n";
  for (const char* method : {"slerp", "nlerp", "euler", "squad"}) {
    const auto r = run_orient({"interp", "--steps", "5", "--method", method}, keys);
    INFO(method << "\n" << r.out << r.err);
    REQUIRE(r.status == 0);
    CHECK(lines(r.out) == 3 * 5 + 1);
    std::istringstream out(r.out);
    std::vector<std::string> rows;
    for (std::string line; std::getline(out, line);) rows.push_back(line);
    // Keyframes come back as their own (normalised) values.
    CHECK(rows[0] == "0 0.5 0.5 0.5 0.5");
    CHECK(rows[10] == "2.5 0 0 0 1");
    CHECK(rows[15] == "4 0.6 0 0.8 0");
    CHECK(numbers(rows[5])[0] == 1);
  }
}

TEST_CASE("interp: --dt samples t0, t0+dt, ... up to the last keyframe, --at exactly the times") {
  const std::string keys = "0 1 0 0 0\n1 0 0 0 1\n";
  const auto r = run_orient({"interp", "--dt", "0.1"}, keys);
  REQUIRE(r.status == 0);
  CHECK(lines(r.out) == 11);
  CHECK(r.out.rfind("1 0 0 0 1\n") == r.out.size() - 10);
  const auto fps = run_orient({"interp", "--dt", "0.04"}, "0 1 0 0 0\n2 0 0 0 1\n");  // 25 fps
  CHECK(lines(fps.out) == 51);
  const auto at = run_orient({"interp", "--at", "0.25,0.75"}, keys);
  CHECK(lines(at.out) == 2);
  CHECK(numbers(at.out)[0] == 0.25);
  // A stream is sampled as it is read, so the times are taken in the order given: a
  // decreasing one is a usage error, not a silent sort.
  const auto back = run_orient({"interp", "--at", "0.75,0.25"}, keys);
  CHECK(back.status == 2);
  CHECK(has(back.err, "0.25 after 0.75"));
  CHECK(back.out.empty());
}

TEST_CASE("interp: the shorter arc, whatever the sign of each keyframe") {
  const auto a = run_orient(words("interp 1 0 0 0  0.6 0.8 0 0 --at 0.5"));
  const auto b = run_orient(words("interp 1 0 0 0  -0.6 -0.8 0 0 --at 0.5"));
  CHECK(a.out == b.out);
  // Every method: keyframes given with flipped signs interpolate as the same rotations
  // (only the keyframes themselves come back with the signs they were given).
  for (const char* method : {"slerp", "nlerp", "euler", "squad"}) {
    const auto plus = run_orient({"interp", "--steps", "2", "--method", method},
                                 "0 1 0 0 0\n1 0.6 0.8 0 0\n2 0 1 0 0\n3 0.6 0 0.8 0\n");
    const auto minus = run_orient({"interp", "--steps", "2", "--method", method},
                                  "0 1 0 0 0\n1 -0.6 -0.8 0 0\n2 0 -1 0 0\n3 0.6 0 0.8 0\n");
    INFO(method);
    const std::vector<double> p = numbers(plus.out), m = numbers(minus.out);
    REQUIRE(p.size() == 35);
    REQUIRE(m.size() == 35);
    for (std::size_t row : {1U, 3U, 5U}) {  // t = 0.5, 1.5, 2.5
      for (std::size_t k = 0; k < 5; ++k) CHECK(p[row * 5 + k] == m[row * 5 + k]);
    }
  }
}

TEST_CASE("interp: named time fields keep their name, other formats work") {
  const auto r = run_orient({"interp", "--from", "euler", "--steps", "2"},
                            "time,alpha,beta,gamma\n0,0,0,0\n10,0,0,90\n");
  CHECK(r.out.rfind("time,alpha,beta,gamma\n0,0,0,0\n5,0,0,", 0) == 0);
  CHECK(numbers(r.out.substr(r.out.find("\n5,"))) .at(3) == Approx(45).epsilon(1e-15));
  CHECK(r.out.substr(r.out.size() - 10) == "10,0,0,90\n");
  const auto j = run_orient({"interp", "--at", "0.5"},
                            "{\"t\":0,\"w\":1,\"x\":0,\"y\":0,\"z\":0}\n{\"t\":1,\"w\":0,\"x\":0,\"y\":0,\"z\":1}\n");
  CHECK(j.out.find("{\"t\":0.5,\"w\":0.7071067811865476,") == 0);
}

TEST_CASE("interp: times that do not strictly increase are invalid input, naming the line") {
  const auto r = run_orient({"interp", "--steps", "2"}, "0 1 0 0 0\n1 0 0 0 1\n1 0 1 0 0\n");
  CHECK(r.status == 3);
  CHECK(r.err.find("stdin:3:1: times must strictly increase: 1 after 1") != std::string::npos);
  CHECK(lines(r.out) == 3);  // what the valid keyframes determine is written
}

TEST_CASE("interp: times outside the keyframes are invalid unless --extrapolate") {
  const auto r = run_orient(words("interp 1 0 0 0  0 0 0 1 --at 1.5"));
  CHECK(r.status == 3);
  CHECK(r.err.find("time 1.5 is outside the keyframes, 0 to 1") != std::string::npos);
  const auto e = run_orient(words("interp 1 0 0 0  0 0 0 1 --at -0.5,1.5 --extrapolate"));
  CHECK(e.status == 0);
  const std::vector<double> v = numbers(e.out);  // 270 and -90 degrees about z
  REQUIRE(v.size() == 10);
  CHECK(v[0] == -0.5);
  CHECK(v[1] == Approx(std::sqrt(0.5)));
  CHECK(v[4] == Approx(-std::sqrt(0.5)));
  CHECK(v[6] == Approx(-std::sqrt(0.5)));
  CHECK(v[9] == Approx(std::sqrt(0.5)));
}

TEST_CASE("interp: usage errors: no sampling, two samplings, bad --dt or --method") {
  CHECK(run_orient(words("interp 1 0 0 0  0 0 0 1")).status == 2);
  CHECK(run_orient(words("interp 1 0 0 0  0 0 0 1 --at 0.5 --steps 2")).status == 2);
  CHECK(run_orient(words("interp 1 0 0 0  0 0 0 1 --dt -1")).status == 2);
  CHECK(run_orient(words("interp 1 0 0 0  0 0 0 1 --at 0.5 --method cubic")).status == 2);
  CHECK(run_orient(words("interp 1 0 0 0 --at 0.5")).status == 2);
}

TEST_CASE("interp: Euler output on one branch, keyframes included") {
  // slerp's samples are written in the ranges (-180, 180]: so is a keyframe given as 200
  // (-160), while one given in range stays byte for byte.
  CHECK(run_orient(words("interp --from euler --dt 0.5"), "t,alpha,beta,gamma\n0,0,0,-164\n1,0,0,200\n2,0,0,-154\n").out ==
        "t,alpha,beta,gamma\n0,0,0,-164\n0.5,0,0,-162\n1,0,0,-160\n1.5,0,0,-157\n2,0,0,-154\n");
  // The Euler method's samples are the given angles interpolated, on the input's branch:
  // its keyframes stay as given (190 to 350 passes 270).
  CHECK(run_orient(words("interp --from euler --method euler --dt 0.5"), "t,alpha,beta,gamma\n0,0,0,190\n1,0,0,350\n").out ==
        "t,alpha,beta,gamma\n0,0,0,190\n0.5,0,0,270\n1,0,0,350\n");
}

TEST_CASE("interp --method euler: the angles in the input's frame and preset, as the other methods read them") {
  // ROS roll (about x, forward) from 0 to 90: halfway, 45 degrees about ROS's x.
  const std::string in = "t,roll,pitch,yaw\n0,0,0,0\n1,90,0,0\n";
  const std::string want = "t,x,y,z,w\n0.5,0.3826834323650898,0,0,0.9238795325112867\n";
  CHECK(run_orient(words("interp --preset ros --from euler --to quat --method euler --at 0.5"), in).out == want);
  // Quaternions read under the preset, interpolated by their angles in its frame.
  CHECK(run_orient(words("interp --preset ros --method euler --at 0.5"),
                   "t,x,y,z,w\n0,0,0,0,1\n1,0.7071067811865476,0,0,0.7071067811865476\n")
            .out == want);
  // Written in another frame, the angles are the rotation's there (45 about FLU's x is
  // 45 about RFU's y), not the input's angles copied.
  CHECK(run_orient(words("interp --frame FLU --to-frame RFU --from euler --method euler --at 0.5"),
                   "t,alpha,beta,gamma\n0,0,0,0\n1,90,0,0\n")
            .out == "t,alpha,beta,gamma\n0.5,0,45,0\n");
}
