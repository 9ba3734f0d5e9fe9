// swing-twist and lookat as a user runs them: options, frames, records, refusals.
// Expected values are closed forms derived by hand.
#include <catch2/catch.hpp>

#include <cmath>

#include "support/close.hpp"
#include "support/process.hpp"

using orient::test::check_close;
using orient::test::has;
using orient::test::numbers;
using orient::test::run_orient;
using orient::test::words;

namespace {

// The numbers of labelled lines ("swing, quaternion (w x y z): 1 0 0 0", a matrix's
// label alone on its line and its rows below), or of plain ones.
std::vector<double> values(const std::string& text) {
  std::vector<double> all;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(at, end - at);
    if (const std::size_t colon = line.rfind(':'); colon != std::string::npos) line = line.substr(colon + 1);
    for (double v : numbers(line)) all.push_back(v);
    at = end + 1;
  }
  return all;
}

}  // namespace

TEST_CASE("swing-twist: Rz(90) Rx(90) about x is the swing Rz(90) after the twist Rx(90)") {
  // extrinsic xyz (90, 0, 90) = Rz(90) Rx(90); Rx is about the axis, Rz about z, perpendicular.
  check_close(values(run_orient(words("swing-twist --axis x --from euler --to euler 90 0 90")).out), {0, 0, 90, 90, 0, 0});
  check_close(values(run_orient(words("swing-twist --axis 1,0,0 --from euler --to-twist-angle 90 0 90")).out), {90});
  check_close(values(run_orient(words("swing-twist --axis 2,0,0 --from euler --to-twist-angle --to-radians 90 0 90")).out),
              {M_PI / 2});
  // A negative axis turns the other way: the twist about -x is -90.
  check_close(values(run_orient(words("swing-twist --axis -x --from euler --to-twist-angle 90 0 90")).out), {-90});
  // --to writes both in the representation asked: the twist Rx(90) as a matrix.
  const std::vector<double> mats = values(run_orient(words("swing-twist --axis x --from euler --to mat 90 0 90")).out);
  REQUIRE(mats.size() == 18);
  check_close({mats.begin() + 9, mats.end()}, {1, 0, 0, 0, 0, -1, 0, 1, 0});
}

TEST_CASE("swing-twist: the axis is in the input's frame, the angle right-handed in its coordinates") {
  // Unreal's yaw 90 is Rz(90) in its own axes: all twist about its z (up).
  check_close(values(run_orient(words("swing-twist --preset unreal --from euler --to-twist-angle --axis z 0 90 0")).out), {90});
  // Its pitch turns left-handed: a pitch of 30 is -30 about y in its (right-handed) numbers.
  check_close(values(run_orient(words("swing-twist --preset unreal --from euler --to-twist-angle --axis y 30 0 0")).out), {-30});
  // FRotator(10, 90, 0) = Rz(90) Ry(-10): twist Rz(90), swing Rz(90) Ry(-10) Rz(-90), a turn
  // of -10 about -x, which Unreal's listing writes as roll -10.
  check_close(values(run_orient(words("swing-twist --preset unreal --from euler --axis z 10 90 0")).out), {0, 0, -10, 0, 90, 0});
}

TEST_CASE("swing-twist: records keep their other fields, and the half turn is said") {
  const auto r = run_orient(words("swing-twist --axis z"), "qw,qx,qy,qz,id\n0,0,0,1,a\n0,1,0,0,b\n");
  CHECK(r.status == 0);
  CHECK(r.out == "swing_w,swing_x,swing_y,swing_z,twist_w,twist_x,twist_y,twist_z,id\n"
                 "1,0,0,0,0,0,0,1,a\n0,1,0,0,1,0,0,0,b\n");
  CHECK(has(r.err, "stdin:3:1: the swing is a half turn"));
  CHECK(run_orient(words("swing-twist --axis z --strict"), "0 1 0 0\n").status == 0);  // a choice, not bad input
  const auto json = run_orient(words("swing-twist --axis z"), "{\"id\":7,\"w\":0,\"x\":0,\"y\":0,\"z\":1}\n");
  CHECK(json.out == "{\"id\":7,\"swing\":[1,0,0,0],\"twist\":[0,0,0,1]}\n");
}

TEST_CASE("swing-twist: refusals name what is wrong") {
  auto refused = [](const std::string& args, const std::string& message) {
    const auto r = run_orient(words(args));
    CHECK(r.status == 2);
    CHECK(has(r.err, message));
  };
  refused("swing-twist 1 0 0 0", "--axis is required");
  refused("swing-twist --axis 0,0,0 1 0 0 0", "--axis 0,0,0: the axis has no direction");
  refused("swing-twist --axis 1,2 1 0 0 0", "found 2 values");
  refused("swing-twist --axis w 1 0 0 0", "--axis: not a number: \"w\"");
  refused("swing-twist --axis z --to all 1 0 0 0", "--to");
  refused("swing-twist --axis z --pose 0 0 0 1 0 0 0", "does not take --pose");
  refused("swing-twist --axis z --continuous 1 0 0 0", "does not take --continuous");
  const auto bad = run_orient(words("swing-twist --axis z"), "1,0,0\n");
  CHECK(bad.status == 3);
  CHECK(has(bad.err, "stdin:1"));
}

TEST_CASE("lookat: forward and up from the frame, as each tool names them") {
  const double h = std::sqrt(0.5);
  // ROS (FLU, quaternions x y z w): looking left (+y) is a quarter turn about +z.
  check_close(values(run_orient(words("lookat --preset ros 0 1 0")).out), {0, 0, h, h});
  check_close(values(run_orient(words("lookat --preset ros --to euler 0 1 0")).out), {0, 0, 90});
  // three.js's Object3D.lookAt turns an object's front, +z (LUF), to the direction: to
  // +x it turns +90 about +y. Its camera looks along -z: to +x, -90 about +y.
  check_close(values(run_orient(words("lookat --preset three 1 0 0")).out), {0, h, 0, h});
  check_close(values(run_orient(words("lookat --preset three --forward-axis -z 1 0 0")).out), {0, -h, 0, h});
  check_close(values(run_orient(words("lookat --preset three --frame RUB 1 0 0")).out), {0, -h, 0, h});
  // Unity (RUF, left-handed) looks along +z: along +x is +90 about +y in its numbers.
  check_close(values(run_orient(words("lookat --preset unity 1 0 0")).out), {0, h, 0, h});
  // Without a frame, RFU: +y forward, +z up; --forward-axis and --up-axis change them.
  check_close(values(run_orient(words("lookat 1 0 0")).out), {h, 0, 0, -h});
  check_close(values(run_orient(words("lookat --forward-axis +x --up-axis +z 0 1 0")).out), {h, 0, 0, h});
  // An up vector given: looking along +x (ROS) with up +y turns z onto y about x, and
  // Rx(t) z = (0, -sin t, cos t) is y at t = -90.
  check_close(values(run_orient(words("lookat --preset ros --to euler 1 0 0 0 1 0")).out), {-90, 0, 0});
}

TEST_CASE("lookat: records of directions and up vectors, other fields kept") {
  const auto r = run_orient(words("lookat --preset ros --to euler"), "name,dx,dy,dz\na,1,0,0\nb,0,1,0\n");
  CHECK(r.status == 0);
  CHECK(r.out == "name,roll,pitch,yaw\na,0,0,0\nb,0,0,90\n");
  const auto up = run_orient(words("lookat --preset ros --to euler"), "{\"dir_x\":1,\"dir_y\":0,\"dir_z\":0,\"up_x\":0,\"up_y\":1,\"up_z\":0}\n");
  CHECK(up.out == "{\"roll\":-90,\"pitch\":0,\"yaw\":0}\n");
  // Parallel to up: the shortest turn, said; a zero direction: a bad record with its line.
  const auto parallel = run_orient(words("lookat --preset ros"), "0 0 1\n");
  CHECK(parallel.status == 0);
  check_close(values(parallel.out), {0, -std::sqrt(0.5), 0, std::sqrt(0.5)});
  CHECK(has(parallel.err, "stdin:1:1: the direction is parallel to up"));
  const auto zero = run_orient(words("lookat"), "1 0 0\n0 0 0\n");
  CHECK(zero.status == 3);
  CHECK(has(zero.err, "stdin:2:1: the direction is zero"));
  CHECK(values(zero.out).size() == 4);  // the record before is written
}

TEST_CASE("lookat: refusals name what is wrong") {
  auto refused = [](const std::string& args, const std::string& message) {
    const auto r = run_orient(words(args));
    CHECK(r.status == 2);
    CHECK(has(r.err, message));
  };
  refused("lookat --forward-axis x --up-axis -x 1 0 0", "--forward-axis and --up-axis are one axis");
  refused("lookat --forward-axis w 1 0 0", "--forward-axis w: give one of +x -x +y -y +z -z");
  refused("lookat --pose 1 0 0", "does not take --pose");
  const auto count = run_orient(words("lookat 1 0 0 1"));
  CHECK(count.status == 2);  // values on the command line: a usage error
  CHECK(has(count.err, "a direction (3 values), or a direction and an up vector (6)"));
}

TEST_CASE("explain swing-twist: the steps of the command's own path, then its output") {
  // q = (1/2)(1, 1, 1, 1) about z: v.a = 1/2, t = |(1/2, 1/2)| = sqrt(1/2), the twist
  // (1/2, 0, 0, 1/2)/t a quarter turn, the swing Ry(90).
  const auto e = run_orient(words("explain swing-twist --axis z 0.5 0.5 0.5 0.5"));
  CHECK(e.status == 0);
  CHECK(has(e.out, "v.a = 0.5, t = |(w, v.a)| = 0.707107"));
  CHECK(has(e.out, "twist = (w, (v.a) a) / t = (0.707107, 0, 0, 0.707107), a turn of 2 atan2(v.a, w) = 90 degrees"));
  CHECK(has(e.out, "swing = q twist^-1 = q (w, -x, -y, -z) of the twist = (0.707107, 0, 0.707107, 0)"));
  const std::string command = run_orient(words("swing-twist --axis z 0.5 0.5 0.5 0.5")).out;
  CHECK(e.out.size() > command.size());
  CHECK(e.out.compare(e.out.size() - command.size(), command.size(), command) == 0);
  CHECK(has(run_orient(words("explain swing-twist --axis z 0 1 0 0")).out, "every twist fits"));
  CHECK(has(run_orient(words("explain lookat 1 0 0")).err, "explain does not take lookat"));
}

TEST_CASE("check --preset unreal: pitch and roll given right-handed is named as the mistake") {
  // FRotator(10, 20, 30) is Rz(20) Ry(-10) Rx(-30); a student's (-10, 20, -30) is that
  // turn written with right-handed pitch and roll.
  const auto r = run_orient(words("check --from euler --preset unreal --given euler 10 20 30 -10 20 -30"));
  CHECK(r.status == 1);
  CHECK(has(r.out, "likely mistake: the angles about x and y given right-handed, which this convention turns the other way"));
  CHECK(run_orient(words("check --from euler --preset unreal --given euler 10 20 30 10 20 30")).status == 0);
}
