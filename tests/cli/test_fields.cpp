// Fields chosen by name, once, in io, for every command: a family is all bare or all under
// one prefix, never a mix; positions by name for --pose; --columns names read by name when
// they are a family; names given twice refused. Rotations of 90 degrees about z throughout:
// the quaternion (s, 0, 0, s), s = cos 45 = 0.7071067811865476, whose Euler angles (xyz)
// are (0, 0, 90), derived by hand.
#include <catch2/catch.hpp>

#include <string>

#include "support/process.hpp"

using orient::test::has;
using orient::test::Result;
using orient::test::run_orient;
using orient::test::words;

namespace {
const std::string kS = "0.7071067811865476";
}

TEST_CASE("fields: t,x,y,z,qx,qy,qz,qw is a position and a quaternion, never qw with the position") {
  const Result r = run_orient(words("quat2euler"), "t,x,y,z,qx,qy,qz,qw\n1,5,6,7,0,0," + kS + "," + kS + "\n");
  CHECK(r.status == 0);
  CHECK(r.err.empty());  // (no "normalised": the position is no part of the quaternion)
  CHECK(r.out == "t,x,y,z,alpha,beta,gamma\n1,5,6,7,0,0,90\n");
  // A mixed family is none: qw with bare x y z.
  const Result mixed = run_orient(words("quat2euler"), "qw,x,y,z\n1,0,0,0\n");
  CHECK(mixed.status == 3);
  CHECK(has(mixed.err, "the header names no rotation fields"));
}

TEST_CASE("fields: --columns names of a family are read by their names, in any order") {
  CHECK(run_orient(words("quat2euler --columns qx,qy,qz,qw"), "a,qx,qy,qz,qw\n1,0,0," + kS + "," + kS + "\n").out ==
        "a,alpha,beta,gamma\n1,0,0,90\n");
  // (x y z w read by name whatever the order given)
  CHECK(run_orient(words("quat2euler --columns qw,qz,qx,qy"), "qx,qy,qz,qw\n0,0," + kS + "," + kS + "\n").out ==
        "alpha,beta,gamma\n0,0,90\n");
  // Unknown names are taken in the representation's order, as given.
  CHECK(run_orient(words("quat2euler --columns d,c,b,a"), "a,b,c,d\n" + kS + ",0,0," + kS + "\n").out ==
        "alpha,beta,gamma\n0,0,90\n");
}

TEST_CASE("fields: a name given twice, an output name twice or one that is passed through, is refused by name") {
  const Result twice = run_orient(words("euler2quat --columns roll,roll,yaw"), "roll,pitch,yaw\n1,2,3\n");
  CHECK(twice.status == 2);
  CHECK(has(twice.err, "roll is given twice"));
  const Result clash = run_orient(words("quat2euler --to-columns a,b,c"), "a,w,x,y,z\n5,1,0,0,0\n");
  CHECK(clash.status == 2);
  CHECK(has(clash.err, "the output field a is also a field of the input"));
  const Result out_twice = run_orient(words("quat2euler --to-columns a,a,c"), "w,x,y,z\n1,0,0,0\n");
  CHECK(out_twice.status == 2);
  CHECK(has(out_twice.err, "a is given twice"));
  // A header or an object naming a field twice: the same error in CSV and JSON.
  const Result csv = run_orient(words("quat2euler"), "w,x,y,z,w\n1,0,0,0,1\n");
  CHECK(csv.status == 3);
  CHECK(has(csv.err, "the header names the field w twice"));
  const Result json = run_orient(words("quat2euler"), "{\"w\":1,\"x\":0,\"y\":0,\"z\":0,\"w\":1}\n");
  CHECK(json.status == 3);
  CHECK(has(json.err, "the field w is given twice"));
}

TEST_CASE("fields: x,y,z angle columns under a sequence listed otherwise suggest --xyz-angles") {
  const Result r = run_orient(words("euler2quat --order zyx --columns x,y,z"), "x,y,z\n0,0,90\n");
  CHECK(r.status == 2);
  CHECK(has(r.err, "give --xyz-angles"));
  const Result header = run_orient(words("euler2quat --order zyx"), "x,y,z\n0,0,90\n");
  CHECK(header.status == 3);
  CHECK(has(header.err, "give --xyz-angles"));
  // With the flag, x y z are the angles about x, y and z: 90 about z.
  CHECK(run_orient(words("euler2quat --order zyx --xyz-angles"), "x,y,z\n0,0,90\n").out ==
        "w,x,y,z\n" + kS + ",0,0," + kS + "\n");
}

TEST_CASE("fields: --pose finds positions by name: TUM, ROS, EuRoC and nested JSON, other fields kept") {
  // p' = R p + t with R = 90 about z, t = (5, 6, 7).
  CHECK(run_orient(words("quat2euler --pose"), "t,x,y,z,qx,qy,qz,qw\n1,5,6,7,0,0," + kS + "," + kS + "\n").out ==
        "t,x,y,z,alpha,beta,gamma\n1,5,6,7,0,0,90\n");
  CHECK(run_orient(words("quat2euler --pose"),
                   "%time,field.header.seq,field.pose.position.x,field.pose.position.y,field.pose.position.z,"
                   "field.pose.orientation.x,field.pose.orientation.y,field.pose.orientation.z,field.pose.orientation.w\n"
                   "1403636579758555392,3,5,6,7,0,0," + kS + "," + kS + "\n")
            .out == "%time,field.header.seq,field.pose.position.x,field.pose.position.y,field.pose.position.z,"
                    "field.pose.orientation.alpha,field.pose.orientation.beta,field.pose.orientation.gamma\n"
                    "1403636579758555392,3,5,6,7,0,0,90\n");
  CHECK(run_orient(words("quat2euler --pose"),
                   "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z [],"
                   "v_RS_R_x [m s^-1],v_RS_R_y [m s^-1],v_RS_R_z [m s^-1]\n"
                   "1403636579758555392,5,6,7," + kS + ",0,0," + kS + ",-0.027876,0.033207,0.800006\n")
            .out == "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_alpha [],q_RS_beta [],q_RS_gamma [],"
                    "v_RS_R_x [m s^-1],v_RS_R_y [m s^-1],v_RS_R_z [m s^-1]\n"
                    "1403636579758555392,5,6,7,0,0,90,-0.027876,0.033207,0.800006\n");
  CHECK(run_orient(words("quat2euler --pose"), "{\"stamp\":1,\"pose\":{\"position\":{\"x\":5,\"y\":6,\"z\":7},"
                                               "\"orientation\":{\"x\":0,\"y\":0,\"z\":" + kS + ",\"w\":" + kS + "}}}\n")
            .out == "{\"stamp\":1,\"pose\":{\"position\":{\"x\":5,\"y\":6,\"z\":7},"
                    "\"orientation\":{\"alpha\":0,\"beta\":0,\"gamma\":90}}}\n");
  // The same object written as CSV: the paths as names.
  CHECK(run_orient(words("quat2euler --pose --output-format csv"),
                   "{\"pose\":{\"orientation\":{\"w\":" + kS + ",\"x\":0,\"y\":0,\"z\":" + kS + "},\"position\":{\"x\":5,\"y\":6,\"z\":7}}}\n")
            .out == "pose.position.x,pose.position.y,pose.position.z,pose.orientation.alpha,pose.orientation.beta,"
                    "pose.orientation.gamma\n5,6,7,0,0,90\n");
  // Velocities are no position: with two x y z families, the one whose prefix says position.
  CHECK(run_orient(words("inverse --pose"), "v_x,v_y,v_z,p_x,p_y,p_z,qw,qx,qy,qz\n9,9,9,1,0,0," + kS + ",0,0," + kS + "\n").out ==
        "v_x,v_y,v_z,p_x,p_y,p_z,qw,qx,qy,qz\n9,9,9,0,1,0," + kS + ",0,0,-" + kS + "\n");
}

TEST_CASE("fields: interp reads the headers convert reads, and a time position under a header means that field") {
  // Blender's frame,rot_x,rot_y,rot_z: halfway from (0, 0, 0) to (0, 0, 90) is (0, 0, 45).
  CHECK(run_orient(words("interp --from euler --preset blender --time-column frame --at 2"),
                   "frame,rot_x,rot_y,rot_z\n1,0,0,0\n3,0,0,90\n")
            .out == "frame,rot_x,rot_y,rot_z\n2,0,0,45\n");
  // --time-column 1 names the header's first field, not a "time" field elsewhere.
  CHECK(run_orient(words("interp --time-column 1 --at 1"), "frame,time,w,x,y,z\n0,10,1,0,0,0\n2,11,0,0,0,1\n").out ==
        "frame,w,x,y,z\n1," + kS + ",0,0,0.7071067811865475\n");
}
