// delta: the motion between records, derived by hand with rotations about z (angles add:
// Rz(a)^-1 Rz(b) = Rz(b - a)) and about two axes (where local and global differ).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "support/process.hpp"

using orient::test::has;
using orient::test::numbers;
using orient::test::Result;
using orient::test::run_orient;
using orient::test::words;

TEST_CASE("delta: consecutive steps, the first record giving none, each written in the later record's place") {
  CHECK(run_orient(words("delta --from euler 0 0 30  0 0 90  0 0 100")).out == "0 0 60\n0 0 10\n");
  const Result r = run_orient(words("delta --from euler"), "frame,alpha,beta,gamma,note\n1,0,0,30,a\n2,0,0,90,b\n3,0,0,100,c\n");
  CHECK(r.out == "frame,alpha,beta,gamma,note\n2,0,0,60,b\n3,0,0,10,c\n");
  // --reference first: each against the first, the first against itself.
  CHECK(run_orient(words("delta --from euler --reference first 0 0 30  0 0 90  0 0 100")).out == "0 0 0\n0 0 60\n0 0 70\n");
  // --reference VALUES: against that rotation.
  CHECK(run_orient({"delta", "--from", "euler", "--reference", "0 0 10", "0", "0", "30"}).out == "0 0 20\n");
}

TEST_CASE("delta: local R_i^-1 R_i+1 and --global R_i+1 R_i^-1 differ when the turns do not commute") {
  // R1 = Rz(90), R2 = Rx(90) Rz(90) (xyz Euler (90, 0, 90): Rz(90) Rx(90); extrinsic: x first).
  // Local: R1^-1 R2 = Rz(-90) Rz(90) Rx(90)... with R2 = Rz(90) Rx(90): R1^-1 R2 = Rx(90).
  // Global: R2 R1^-1 = Rz(90) Rx(90) Rz(-90) = a quarter turn about Rz(90) x = y: Ry(90).
  CHECK(run_orient(words("delta --from euler --to axis 0 0 90  90 0 90")).out == "1 0 0 90\n");
  CHECK(run_orient(words("delta --from euler --to axis --global 0 0 90  90 0 90")).out == "0 1 0 90\n");
}

TEST_CASE("delta --pose: T_i^-1 T_i+1, as evo's relative pose") {
  // T1 = (I, (1, 0, 0)), T2 = (Rz(90), (1, 2, 0)): T1^-1 T2 = (Rz(90), (0, 2, 0)).
  CHECK(run_orient(words("delta --pose --to euler"), "tx,ty,tz,qw,qx,qy,qz\n1,0,0,1,0,0,0\n1,2,0,0.7071067811865476,0,0,0.7071067811865476\n")
            .out == "tx,ty,tz,alpha,beta,gamma\n0,2,0,0,0,90\n");
  // In the body frame of a turned pose: T1 = (Rz(90), 0), T2 = (Rz(90), (0, 1, 0)): the step
  // (0, 1, 0) in the world is (1, 0, 0) seen from T1 (R^T t).
  CHECK(run_orient(words("delta --pose --from euler 0 0 0 0 0 90  0 1 0 0 0 90")).out == "1 0 0 0 0 0\n");
  CHECK(run_orient(words("delta --pose --global --from euler 0 0 0 0 0 90  0 1 0 0 0 90")).out == "0 1 0 0 0 0\n");
}

TEST_CASE("delta --to angle and --to angular-velocity: degrees, and degrees per second from exact times") {
  CHECK(run_orient(words("delta --from euler --to angle 0 0 30  0 0 90  0 0 100")).out == "60\n10\n");
  CHECK(run_orient(words("delta --from euler --to angle --radians 0 0 0  0 0 pi/2")).out == "1.5707963267948966\n");
  // 90 degrees in 0.5 s: 180 degrees a second about z; the time and other fields kept.
  const Result r = run_orient(words("delta --to angular-velocity"),
                              "t,w,x,y,z,note\n0,1,0,0,0,a\n0.5,0.7071067811865476,0,0,0.7071067811865476,b\n1.5,0,0,0,1,c\n");
  CHECK(r.out == "t,wx [deg/s],wy [deg/s],wz [deg/s],note\n0.5,0,0,180,b\n1.5,0,0,90,c\n");
  // Nanoseconds: 1 ms apart, 0.09 degrees (pi/2000 rad about z is 90 degrees a second).
  const Result ns = run_orient(words("delta --to angular-velocity --time-unit ns --radians --from euler"),
                               "t,alpha,beta,gamma\n1403636579758555392,0,0,0\n1403636579759555392,0,0,0.0015707963267948966\n");
  const std::vector<double> w = numbers(ns.out.substr(ns.out.rfind('\n', ns.out.size() - 2) + 1));
  REQUIRE(w.size() == 4);
  CHECK(ns.out.find("1403636579759555392,") != std::string::npos);  // the stamp, digit for digit
  CHECK(std::abs(w[3] - 1.5707963267948966) < 1e-9);
  CHECK(run_orient(words("delta --to angle"), "w,x,y,z\n1,0,0,0\n0,0,0,1\n").out == "angle [deg]\n180\n");
  CHECK(run_orient(words("delta --to angle --radians"), "w,x,y,z\n1,0,0,0\n1,0,0,0\n").out == "angle [rad]\n0\n");
  // Times must increase; angular velocity needs times.
  CHECK(run_orient(words("delta --to angular-velocity"), "t,w,x,y,z\n1,1,0,0,0\n1,1,0,0,0\n").status == 3);
  CHECK(run_orient(words("delta --to angular-velocity --reference first"), "").status == 2);
}

TEST_CASE("delta --to angular-velocity: the vector in the output's frame, the preset's axes") {
  // 0.2 rad in 1 s about the frame's own x (ROS: forward; aerospace: the nose) and y (Unity:
  // up): q = (cos 0.1, sin 0.1 e) as the preset lists it. The velocity comes out about the
  // same axis of the same frame, 0.2 rad/s, whatever the reference frame orient works in.
  const std::string s = "0.09983341664682815", c = "0.9950041652780258";
  const Result ros = run_orient(words("delta --preset ros --radians --to angular-velocity"),
                                "t,x,y,z,w\n0,0,0,0,1\n1," + s + ",0,0," + c + "\n");
  CHECK(ros.out == "t,wx [rad/s],wy [rad/s],wz [rad/s]\n1,0.2,0,0\n");
  const Result aero = run_orient(words("delta --preset aerospace --radians --to angular-velocity"),
                                 "t,w,x,y,z\n0,1,0,0,0\n1," + c + "," + s + ",0,0\n");
  CHECK(aero.out == "t,wx [rad/s],wy [rad/s],wz [rad/s]\n1,0.2,0,0\n");
  const Result unity = run_orient(words("delta --preset unity --radians --to angular-velocity"),
                                  "t,x,y,z,w\n0,0,0,0,1\n1,0," + s + ",0," + c + "\n");
  CHECK(unity.out == "t,wx [rad/s],wy [rad/s],wz [rad/s]\n1,0,0.2,0\n");
  // Read in ROS's FLU, written in Blender's RFU: ROS's x (forward) is RFU's y.
  const Result moved = run_orient(words("delta --frame FLU --to-frame RFU --scalar-last --radians --to angular-velocity"),
                                  "t,x,y,z,w\n0,0,0,0,1\n1," + s + ",0,0," + c + "\n");
  CHECK(moved.out == "t,wx [rad/s],wy [rad/s],wz [rad/s]\n1,0,0.2,0\n");
}

TEST_CASE("delta --time-column with --columns: the time is read with the group, written back first") {
  // 90 degrees about z in 1 s; the field a passes through.
  const Result r = run_orient(words("delta --to angular-velocity --time-column stamp --columns qw,qx,qy,qz"),
                              "stamp,a,qw,qx,qy,qz\n0,5,1,0,0,0\n1,6,0.7071067811865476,0,0,0.7071067811865476\n");
  CHECK(r.status == 0);
  CHECK(r.out == "stamp,wx [deg/s],wy [deg/s],wz [deg/s],a\n1,0,0,90,6\n");
}
