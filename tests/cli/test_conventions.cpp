// Per-side conventions (issue 10): every convention flag sets both sides, a --to- flag
// the output's. Expected values are closed forms derived by hand, not the code under test.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "support/close.hpp"
#include "support/process.hpp"
#include "support/reference.hpp"

using orient::test::check_close;
using orient::test::has;
using orient::test::numbers;
using orient::test::run_orient;
using orient::test::words;

namespace {

constexpr double kHalf = 0.7071067811865476;  // sqrt(1/2), correctly rounded

}  // namespace

TEST_CASE("conventions: --to-order re-expresses Euler angles in one command") {
  // Extrinsic xyz (a, b, c) is Rz(c) Ry(b) Rx(a), which intrinsic ZYX lists as (c, b, a).
  check_close(numbers(run_orient(words("convert --from euler --to euler --order xyz --to-order ZYX 10 20 30")).out),
              {30, 20, 10});
  check_close(numbers(run_orient(words("convert --from euler --to euler --to-order ZYX 30 0 0")).out),
              {0, 0, 30});
}

TEST_CASE("conventions: --to-scalar-first, --to-radians and --to-row-vectors change only the output") {
  CHECK(run_orient(words("convert --from quat --to quat --scalar-last --to-scalar-first 0 0 0.7071067811865476 0.7071067811865476")).out ==
        "0.7071067811865476 0 0 0.7071067811865476\n");
  check_close(numbers(run_orient(words("convert --from euler --to euler --to-radians 180 0 0")).out), {M_PI, 0, 0});
  // Rz(90) = [[0,-1,0],[1,0,0],[0,0,1]]; for row vectors, its transpose.
  CHECK(numbers(run_orient(words("euler2mat --to-row-vectors 0 0 90")).out) ==
        std::vector<double>{0, 1, 0, -1, 0, 0, 0, 0, 1});
  CHECK(numbers(run_orient(words("euler2mat --row-vectors --to-column-vectors 0 0 90")).out) ==
        std::vector<double>{0, -1, 0, 1, 0, 0, 0, 0, 1});
  // Read as radians, written as degrees.
  check_close(numbers(run_orient(words("convert --from euler --to euler --radians --to-degrees 3.141592653589793 0 0")).out),
              {180, 0, 0});
}

TEST_CASE("conventions: --xyz-angles lists the angles x y z whatever the sequence") {
  // 90 degrees about x, listed first whatever the sequence: (cos 45, sin 45, 0, 0).
  CHECK(numbers(run_orient(words("euler2quat --order zxy --xyz-angles 90 0 0")).out) ==
        std::vector<double>{kHalf, kHalf, 0, 0});
  // zxy takes its angles as (z, x, y): listed x y z = (30, 45, 60) is (60, 30, 45) in order.
  CHECK(run_orient(words("euler2quat --order zxy --xyz-angles 30 45 60")).out ==
        run_orient(words("euler2quat --order zxy 60 30 45")).out);
  // and written back in the same listing: 90 about y comes out as (0, 90, 0).
  check_close(numbers(run_orient(words("quat2euler --order zxy --xyz-angles 0.7071067811865476 0 0.7071067811865476 0")).out),
              {0, 90, 0});
  const auto r = run_orient(words("euler2quat --order zxz --xyz-angles 1 2 3"));
  CHECK(r.status == 2);
  CHECK(has(r.err, "--xyz-angles"));
}

TEST_CASE("conventions: --to-columns names the output fields") {
  const auto r = run_orient({"quat2euler", "--to-columns", "roll,pitch,yaw"}, "t,w,x,y,z\n0,1,0,0,0\n");
  CHECK(r.out == "t,roll,pitch,yaw\n0,0,0,0\n");
  const auto j = run_orient({"quat2euler", "--to-columns", "rx,ry,rz"}, "{\"quat\":[1,0,0,0]}\n");
  CHECK(j.out == "{\"rx\":0,\"ry\":0,\"rz\":0}\n");
  CHECK(run_orient({"quat2euler", "--to-columns", "a,b"}, "w,x,y,z\n1,0,0,0\n").status == 2);
}

TEST_CASE("conventions: contradicting --to- flags are a usage error") {
  CHECK(run_orient(words("euler2quat --to-radians --to-degrees 1 2 3")).status == 2);
  CHECK(run_orient(words("convert --from quat --to quat --to-scalar-last --to-scalar-first 1 0 0 0")).status == 2);
  CHECK(run_orient(words("euler2euler --to-order xyy 1 2 3")).status == 2);
}

TEST_CASE("conventions: interp --method euler with another output sequence goes through the rotation") {
  // Halfway from the identity to Rx(90) is Rx(45); intrinsic ZYX lists it (0, 0, 45).
  check_close(numbers(run_orient(words("interp --from euler --method euler --to-order ZYX 0 0 0  90 0 0 --at 0.5")).out),
              {0.5, 0, 0, 45});
}

TEST_CASE("frames: a turn about Unity's up axis is a turn the other way about Blender's +z") {
  // RUF (x right, y up, z forward) is left-handed, RFU right-handed. The same physical turn,
  // clockwise seen from above, is +90 about +y in Unity and -90 about +z, that is +90
  // about -z, in Blender.
  CHECK(run_orient(words("convert --from axis --to axis --frame RUF --to-frame RFU 0 1 0 90")).out ==
        "0 0 -1 90\n");
  // Points move with the frame: Unity's up (0, 1, 0) is Blender's (0, 0, 1)...
  CHECK(run_orient(words("rotate --frame RUF --to-frame RFU 1 0 0 0  0 1 0")).out == "0 0 1\n");
  // ... and Unity's forward turned 90 about up is its right, Blender's +x.
  CHECK(run_orient(words("rotate --frame RUF --to-frame RFU 0.7071067811865476 0 0.7071067811865476 0  0 0 1")).out ==
        "1 0 0\n");
}

TEST_CASE("frames: world frames, and right-handed body frames keep the angle") {
  // NED's z is down: a yaw about +z in NED is a turn about -z (down) in ENU.
  CHECK(run_orient(words("convert --from axis --to axis --frame NED --to-frame ENU 0 0 1 90")).out ==
        "0 0 -1 90\n");
  // FLU's up is RDF's -y (RDF's y points down).
  CHECK(run_orient(words("convert --from axis --to axis --frame FLU --to-frame RDF 0 0 1 90")).out ==
        "0 -1 0 90\n");
  // Round trip through a left-handed frame and back.
  CHECK(run_orient(words("convert --from quat --to quat --frame RUF --to-frame RUF 0.5 0.5 0.5 0.5")).out ==
        "0.5 0.5 0.5 0.5\n");
}

TEST_CASE("frames: a code that is not three different axes of one family is a usage error") {
  for (const char* code : {"RRU", "RLU", "RU", "RUFX", "RFN", "XYZ"}) {
    const auto r = run_orient({"euler2quat", "--frame", code, "1", "2", "3"});
    CHECK(r.status == 2);
    CHECK(has(r.err, "--frame"));
  }
  CHECK(run_orient(words("euler2quat --to-frame RUF 1 2 3")).status == 2);  // needs --frame
}

TEST_CASE("convert --to all: every representation at once, labelled in text, one member each in JSON") {
  // 90 degrees about z: quaternion (sqrt 1/2, 0, 0, sqrt 1/2), Rz(90), angle pi/2 about z,
  // modified Rodrigues parameters tan(22.5 degrees) = sqrt 2 - 1 = 0.41421356237309505 about
  // z, written 0.4142135623730951: v / (1 + w) of the rounded sin and cos of 45 degrees,
  // one ulp above the correctly rounded value.
  CHECK(run_orient(words("convert --from euler --to all 0 0 90")).out ==
        "quaternion (w x y z): 0.7071067811865476 0 0 0.7071067811865476\n"
        "matrix (by rows, p' = M p):\n"
        "  0 -1 0\n"
        "  1 0 0\n"
        "  0 0 1\n"
        "euler (xyz, degrees): 0 0 90\n"
        "axis-angle (x y z angle, degrees): 0 0 1 90\n"
        "rotation vector (radians): 0 0 1.5707963267948966\n"
        "modified Rodrigues parameters: 0 0 0.4142135623730951\n");
  CHECK(run_orient(words("convert --from euler --to all --output-format jsonl 0 0 90")).out ==
        "{\"quat\":[0.7071067811865476,0,0,0.7071067811865476],\"mat\":[[0,-1,0],[1,0,0],[0,0,1]],"
        "\"euler\":[0,0,90],\"axis\":[0,0,1,90],\"rotvec\":[0,0,1.5707963267948966],\"mrp\":[0,0,0.4142135623730951]}\n");
  const auto csv = run_orient({"convert", "--from", "euler", "--to", "all"}, "alpha,beta,gamma,t\n0,0,90,1\n");
  CHECK(csv.out ==
        "w,x,y,z,m11,m12,m13,m21,m22,m23,m31,m32,m33,alpha,beta,gamma,ax,ay,az,angle,rx,ry,rz,mrp_x,mrp_y,mrp_z,t\n"
        "0.7071067811865476,0,0,0.7071067811865476,0,-1,0,1,0,0,0,0,1,0,0,90,0,0,1,90,0,0,1.5707963267948966,0,0,"
        "0.4142135623730951,1\n");
  // all is written, never read.
  CHECK(run_orient(words("convert --from all --to quat 1 0 0 0")).status == 2);
}

TEST_CASE("presets: euler2quat --preset unity 30 45 60 is Unity's Quaternion.Euler(30, 45, 60)") {
  // Unity writes x y z w; the values are those of qy(45) qx(30) qz(60), the issue's.
  CHECK(run_orient(words("euler2quat --preset unity 30 45 60")).out ==
        "0.39190383732912004 0.2005621211465751 0.360423405650356 0.8223631719059994\n");
}

TEST_CASE("presets: the frames of two tools, derived by hand") {
  // An asset's own directions: Unity RUF (it faces +z) to Blender LBU (it faces -y, as
  // Blender's Front view sees it): its right +x is Blender's -x, up +y is +z, front +z is
  // -y, a change of handedness (det -1). Unity's (0, 90, 0) turns its front to its right;
  // in Blender -y to -x, which is -90 about z.
  check_close(numbers(run_orient(words("convert --from euler --to euler --preset unity --to-preset blender 0 90 0")).out),
              {0, 0, -90});
  // Unity's (90, 0, 0) tips up (+y) to the front (+z); in Blender up +z to the front -y is
  // +90 about x.
  check_close(numbers(run_orient(words("convert --from euler --to euler --preset unity --to-preset blender 90 0 0")).out),
              {90, 0, 0});
  // Blender LBU to three.js LUF: x stays, up z is y, back y is -z (det +1): a turn
  // about Blender's up is the same turn about three's y.
  check_close(numbers(run_orient(words("convert --from euler --to euler --preset blender --to-preset three 0 0 90")).out),
              {0, 90, 0});
  // ROS FLU to aerospace NED (read facing north: FRD): y and z change sign (det +1).
  // Yaw left (+90 about up) is -90 about down; roll stays, pitch changes sign.
  check_close(numbers(run_orient(words("convert --from euler --to euler --preset ros --to-preset aerospace 30 20 90")).out),
              {-90, -20, 30});
}

TEST_CASE("presets: glTF to Unity as UnityGLTF and glTFast import it, UniGLTF's variant by name") {
  // UnityGLTF, Runtime/Scripts/Extensions/SchemaExtensions.cs: CoordinateSpaceConversionScale
  // = (-1, 1, 1) ("glTF: +Y up, +Z forward, -X right"), so a position (x, y, z) becomes
  // (-x, y, z) and a rotation's axis (x, y, z), flipped for the handedness, (x, -y, -z)
  // about the same w (ToUnityQuaternionConvert). glTFast does the same.
  CHECK(run_orient(words("convert --from quat --to quat --preset gltf --to-preset unity 0.5 0.5 0.5 0.5")).out ==
        "0.5 -0.5 -0.5 0.5\n");
  CHECK(run_orient(words("convert --pose --from quat --to quat --preset gltf --to-preset unity 1 2 3 0.5 0.5 0.5 0.5")).out ==
        "-1 2 3 0.5 -0.5 -0.5 0.5\n");
  // And back.
  CHECK(run_orient(words("convert --from quat --to quat --preset unity --to-preset gltf 0.5 -0.5 -0.5 0.5")).out ==
        "0.5 0.5 0.5 0.5\n");
  // UniGLTF and UniVRM (UnityExtensions.ReverseZ: the axis (x, y, -z), the angle negated,
  // so the quaternion (-x, -y, z, w)) read glTF's front as -Z, a camera's: --frame RUB.
  CHECK(run_orient(words("convert --from quat --to quat --preset gltf --frame RUB --to-preset unity 0.5 0.5 0.5 0.5")).out ==
        "-0.5 -0.5 0.5 0.5\n");
  // Blender through its glTF exporter (x, z, -y) and UnityGLTF: (-x, z, -y), a position.
  CHECK(run_orient(words("convert --pose --from quat --to quat --preset blender --to-preset unity 1 2 3 1 0 0 0")).out ==
        "-1 3 -2 0 0 0 1\n");
  // ROS to Unity as Unity Robotics' ROS-TCP-Connector (FLU to RUF: (x, y, z) is (-y, z, x)).
  CHECK(run_orient(words("convert --pose --from quat --to quat --preset ros --to-preset unity 1 2 3 0 0 0 1")).out ==
        "-2 3 1 0 0 0 1\n");
}

TEST_CASE("presets: flags override a preset, --to- flags the --to-preset") {
  // Unity lists x y z w; --scalar-first puts w first on both sides.
  CHECK(run_orient(words("euler2quat --preset unity --scalar-first 0 0 90")).out == "0.7071067811865476 0 0 0.7071067811865476\n");
  CHECK(run_orient(words("euler2quat --preset unity --to-scalar-first 0 0 90")).out == "0.7071067811865476 0 0 0.7071067811865476\n");
  // --order after --preset blender keeps Blender's listing (x y z) in the new sequence:
  // extrinsic zyx with angles listed x y z, 90 about x then 90 about... here only z turns.
  check_close(numbers(run_orient(words("convert --from euler --to quat --preset blender --order zyx 0 0 90")).out),
              {0.7071067811865476, 0, 0, 0.7071067811865476});
  // three's matrices are column by column; --row-major lists them row by row. Rz(90).
  CHECK(numbers(run_orient(words("euler2mat --preset three 0 0 90")).out) == std::vector<double>{0, 1, 0, -1, 0, 0, 0, 0, 1});
  CHECK(numbers(run_orient(words("euler2mat --preset three --row-major 0 0 90")).out) == std::vector<double>{0, -1, 0, 1, 0, 0, 0, 0, 1});
  // A preset without a frame on one side changes conventions, not axes.
  CHECK(run_orient(words("convert --from quat --to quat --preset scipy --to-preset unity 0 0 0.6 0.8")).out == "0 0 0.6 0.8\n");
  CHECK(run_orient(words("convert --from quat --to quat --preset unity --to-preset scipy 0 0 0.6 0.8")).out == "0 0 0.6 0.8\n");
}

TEST_CASE("presets: field names follow the preset") {
  CHECK(run_orient(words("quat2euler --preset ros"), "x,y,z,w\n0,0,0,1\n").out == "roll,pitch,yaw\n0,0,0\n");
  CHECK(run_orient(words("quat2euler --preset aerospace"), "w,x,y,z\n1,0,0,0\n").out == "yaw,pitch,roll\n0,0,0\n");
  CHECK(run_orient(words("quat2euler --preset godot"), "x,y,z,w\n0,0,0,1\n").out == "x,y,z\n0,0,0\n");
  // and are read back: ROS's roll pitch yaw, in any order of columns.
  CHECK(run_orient(words("euler2quat --preset ros"), "yaw,roll,pitch\n0,0,0\n").out == "x,y,z,w\n0,0,0,1\n");
}

TEST_CASE("presets: unknown names and contradictions are usage errors") {
  const auto unknown = run_orient(words("euler2quat --preset houdini 1 2 3"));
  CHECK(unknown.status == 2);
  CHECK(has(unknown.err, "--preset houdini: expected one of blender maya three unity unreal godot ros aerospace gltf opengl scipy"));
  const auto proper = run_orient(words("euler2quat --preset blender --order zxz 1 2 3"));
  CHECK(proper.status == 2);
  CHECK(has(proper.err, "--preset blender lists the angles about x, y and z, but zxz turns twice"));
  CHECK(run_orient(words("euler2quat --scalar-last --scalar-first 1 2 3")).status == 2);
  CHECK(run_orient(words("euler2quat --preset scipy --to-frame RUF 1 2 3")).status == 2);  // no input frame
}

TEST_CASE("presets: orient presets lists every preset with what it sets") {
  const auto all = run_orient(words("presets"));
  CHECK(all.status == 0);
  for (const char* name : {"blender", "maya", "three", "unity", "unreal", "godot", "ros", "aerospace", "gltf", "opengl", "scipy"}) {
    CHECK(has(all.out, std::string("\n") + name + " ") == (std::string(name) != "blender"));
  }
  CHECK(all.out.rfind("blender ", 0) == 0);
  const auto one = run_orient(words("presets unity"));
  CHECK(has(one.out, "sets: euler zxy listed x y z, quaternion x y z w, matrix row by row for column vectors, frame RUF"));
  CHECK(run_orient(words("presets houdini")).status == 2);
}

namespace {

using orient::Mat3;
using orient::Vec3;

// A frame's axes as columns in the reference frame RFU, from its letters (E, N: a viewer
// facing north), coded apart from orient's frame module.
Mat3 frame_axes(const std::string& code) {
  Mat3 m(0.0);
  for (int k = 0; k < 3; ++k) {
    Vec3 d(0.0);
    switch (code[static_cast<std::size_t>(k)]) {
      case 'R': case 'E': d = {1, 0, 0}; break;
      case 'L': case 'W': d = {-1, 0, 0}; break;
      case 'F': case 'N': d = {0, 1, 0}; break;
      case 'B': case 'S': d = {0, -1, 0}; break;
      case 'U': d = {0, 0, 1}; break;
      default: d = {0, 0, -1}; break;  // D
    }
    m[k] = d;
  }
  return m;
}

// FRotator::Quaternion() (Unreal Engine 4.27, UnrealMath.cpp) as a matrix for column
// vectors (the lecture's formula).
Mat3 unreal_matrix(double pitch, double yaw, double roll) {
  const double h = M_PI / 360;
  const double sp = std::sin(pitch * h), cp = std::cos(pitch * h), sy = std::sin(yaw * h),
               cy = std::cos(yaw * h), sr = std::sin(roll * h), cr = std::cos(roll * h);
  const double x = cr * sp * sy - sr * cp * cy, y = -cr * sp * cy - sr * cp * sy,
               z = cr * cp * sy - sr * sp * cy, w = cr * cp * cy + sr * sp * sy;
  return orient::test::rows(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y));
}

}  // namespace

TEST_CASE("presets: --to-preset unreal from every preset is the same turn in Unreal's axes") {
  // A turn R given in a preset's frame A is M_A R M_A^T in RFU and M_U^T M_A R M_A^T M_U
  // in Unreal's FRU (left-handed: M_U is a reflection, and the product is still a
  // rotation). The FRotator written must make that matrix by Unreal's own formula.
  const Mat3 turn = orient::test::elementary(2, 0.7) * orient::test::elementary(1, -0.4) *
                    orient::test::elementary(0, 1.9);
  std::string nine;  // row by row, every digit (%.17g reads back as the same double)
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      char text[32];
      std::snprintf(text, sizeof text, " %.17g", orient::element(turn, r, c));
      nine += text;
    }
  }
  const Mat3 unreal = frame_axes("FRU");
  for (const auto& [name, frame] : std::vector<std::pair<std::string, std::string>>{
           {"blender", "LBU"}, {"maya", "LUF"}, {"three", "LUF"}, {"unity", "RUF"}, {"unreal", "FRU"},
           {"godot", "LUF"}, {"ros", "FLU"}, {"aerospace", "NED"}, {"gltf", "LUF"}, {"opengl", "LUF"},
           {"scipy", "FRU"}}) {  // scipy names no frame: the numbers are taken as Unreal's
    INFO("--preset " << name);
    const auto r = run_orient(words("convert --from mat --to euler --preset " + name +
                                    " --column-vectors --row-major --to-preset unreal" + nine));
    REQUIRE(r.status == 0);
    const std::vector<double> rot = numbers(r.out);
    REQUIRE(rot.size() == 3);
    const Mat3 a = frame_axes(frame);
    const Mat3 want = glm::transpose(unreal) * a * turn * glm::transpose(a) * unreal;
    CHECK(orient::test::mat_gap(unreal_matrix(rot[0], rot[1], rot[2]), want) < 1e-12);
  }
}
