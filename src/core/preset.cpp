#include "core/preset.hpp"

#include <array>
#include <cctype>

namespace orient {

namespace {

// Each row is checked against the tool itself where it runs here (tests/oracles: bpy,
// three, scipy) and otherwise against the cited formula, coded apart in
// tests/core/test_preset.cpp.
const std::array<Preset, 11> kPresets = {{
    {.name = "blender",
     .tool = "Blender (mathutils Euler, Quaternion, Matrix)",
     .order = "xyz",  // Blender's 'XYZ': R = Rz Ry Rx
     .xyz_angles = true,
     .scalar_last = false,
     .row_vectors = false,
     .column_major = false,
     .frame = "LBU",  // an asset's own left, back, up: its front faces -Y (Blender's Front view)
     .angle_unit = "radians in Python, degrees in the interface",
     .source = "bpy (PyPI), mathutils.Euler.to_quaternion and to_matrix, run by tests/oracles"},
    {.name = "maya",
     .tool = "Maya (rotateOrder, MEulerRotation, MQuaternion, MMatrix)",
     .order = "xyz",  // rotate order xyz: R = Rz Ry Rx for column vectors
     .xyz_angles = true,
     .scalar_last = true,
     .row_vectors = true,  // "matrices are post-multiplied in Maya": p' = p M
     .column_major = false,
     .frame = "LUF",
     .angle_unit = "degrees in attributes, radians in the API",
     .source = "Autodesk: Maya transform node reference (p' = p * M); FBX SDK, Computing "
               "Transformation Matrices (order XYZ: R = Rz * Ry * Rx)"},
    {.name = "three",
     .tool = "three.js (Euler, Quaternion, Matrix4.elements)",
     .order = "XYZ",  // three's 'XYZ' is intrinsic: R = Rx Ry Rz
     .xyz_angles = true,
     .scalar_last = true,
     .row_vectors = false,
     .column_major = true,
     .frame = "LUF",
     .angle_unit = "radians",
     .source = "three (npm), Quaternion.setFromEuler and Matrix4.makeRotationFromEuler, run by "
               "tests/oracles"},
    {.name = "unity",
     .tool = "Unity (Transform.eulerAngles, Quaternion.Euler, Matrix4x4)",
     .order = "zxy",  // "z degrees around the z axis, x ... x axis, and y ... y axis"
     .xyz_angles = true,
     .scalar_last = true,
     .row_vectors = false,
     .column_major = false,  // m<row><column>, as Matrix4x4.ToString prints it
     .frame = "RUF",
     .angle_unit = "degrees",
     .source = "Unity Scripting Reference, Quaternion.Euler and Matrix4x4"},
    {.name = "unreal",
     .tool = "Unreal Engine (FRotator pitch yaw roll, FQuat, FMatrix)",
     // FRotator::Quaternion() is, in Unreal's own axes, the right-handed
     // Rz(yaw) Ry(-pitch) Rx(-roll): its pitch and roll turn left-handed.
     .order = "ZYX",
     .xyz_angles = true,
     .rpy_names = true,
     .listed_axes = "yzx",  // FRotator(Pitch, Yaw, Roll)
     .negated_axes = "xy",
     .scalar_last = true,   // FQuat(X, Y, Z, W)
     .row_vectors = true,   // FMatrix::TransformVector: v M, the axes are its rows
     .column_major = false,
     .frame = "FRU",        // X forward, Y right, Z up: left-handed
     .angle_unit = "degrees",
     .source = "Unreal Engine 4.27, Runtime/Core/Private/Math/UnrealMath.cpp: "
               "FRotator::Quaternion, FQuat::Rotator, FQuat::ToMatrix"},
    {.name = "godot",
     .tool = "Godot 4 (Node3D.rotation, Basis, Quaternion)",
     .order = "YXZ",  // EULER_ORDER_YXZ, the default: ymat * xmat * zmat
     .xyz_angles = true,
     .scalar_last = true,
     .row_vectors = false,
     .column_major = true,  // Basis(x_axis, y_axis, z_axis), Transform3D(...) lists columns
     .frame = "LUF",
     .angle_unit = "radians (rotation), degrees (rotation_degrees)",
     .source = "Godot core/math/basis.cpp, Basis::from_euler; Basis class reference"},
    {.name = "ros",
     .tool = "ROS (tf2 setRPY and getRPY, geometry_msgs/Quaternion)",
     .order = "xyz",  // fixed axes: roll about x, pitch about y, yaw about z
     .rpy_names = true,
     .scalar_last = true,
     .row_vectors = false,
     .column_major = false,
     .frame = "FLU",
     .angle_unit = "radians",
     .source = "tf2 LinearMath/Quaternion.h, Quaternion::setRPY; REP 103 (body axes FLU)"},
    {.name = "aerospace",
     .tool = "Aerospace (yaw, pitch, roll: the 3-2-1 sequence, body to NED)",
     .order = "ZYX",  // R = Rz(yaw) Ry(pitch) Rx(roll)
     .rpy_names = true,
     .scalar_last = false,
     .row_vectors = false,
     .column_major = false,
     .frame = "NED",
     .angle_unit = "degrees or radians",
     .source = "Stevens and Lewis, Aircraft Control and Simulation (body to NED, 3-2-1); "
               "Diebel, Representing Attitude (2006)"},
    {.name = "gltf",
     .tool = "glTF 2.0 (node rotation, node matrix)",
     .scalar_last = true,
     .row_vectors = false,
     .column_major = true,
     .frame = "LUF",
     .source = "glTF 2.0 specification: node.rotation (x, y, z, w), node.matrix column-major, "
               "right-handed with +Y up"},
    {.name = "opengl",
     .tool = "OpenGL and GLSL (matrices; the camera looks down -z)",
     .row_vectors = false,
     .column_major = true,
     .frame = "LUF",
     .source = "OpenGL 4.6 specification: glUniformMatrix with transpose GL_FALSE takes columns"},
    {.name = "scipy",
     .tool = "SciPy (scipy.spatial.transform.Rotation)",
     .scalar_last = true,
     .row_vectors = false,
     .column_major = false,
     .angle_unit = "radians unless degrees=True",
     .source = "scipy (PyPI), Rotation.from_euler, as_quat, as_matrix, run by tests/oracles; "
               "its sequence letters mean what orient's mean"},
}};

}  // namespace

std::span<const Preset> presets() { return kPresets; }

const Preset* find_preset(std::string_view name) {
  for (const Preset& p : kPresets) {
    if (p.name.size() != name.size()) continue;
    bool same = true;
    for (std::size_t k = 0; k < name.size(); ++k) {
      same = same && std::tolower(static_cast<unsigned char>(name[k])) == p.name[k];
    }
    if (same) return &p;
  }
  return nullptr;
}

void apply_preset(const Preset& p, Convention& conv) {
  if (!p.order.empty()) {
    conv.order = *parse_euler_order(p.order);
    conv.xyz_angles = p.xyz_angles;
    conv.rpy_names = p.rpy_names;
    conv.listed_axes = {0, 1, 2};
    for (std::size_t k = 0; k < 3 && p.xyz_angles; ++k) conv.listed_axes[k] = p.listed_axes[k] - 'x';
    conv.negated_axes = 0;
    for (char a : p.negated_axes) conv.negated_axes |= 1U << (a - 'x');
  }
  conv.scalar_last = p.scalar_last.value_or(conv.scalar_last);
  conv.row_vectors = p.row_vectors.value_or(conv.row_vectors);
  conv.column_major = p.column_major.value_or(conv.column_major);
  if (!p.frame.empty()) conv.frame = parse_frame(p.frame);
}

std::string describe_preset(const Preset& p) {
  std::string d;
  auto add = [&d](std::string_view part) {
    if (!d.empty()) d += ", ";
    d += part;
  };
  if (!p.order.empty()) {
    std::string e = "euler ";
    e += p.order;
    Convention c;
    apply_preset(p, c);
    if (const std::string listing = euler_listing_words(c); !listing.empty()) (e += ' ') += listing;
    if (p.rpy_names && !p.negated_axes.empty()) e += ',';
    if (p.rpy_names) {
      e += " named";
      for (const std::string& name : field_names(Rep::euler, c, 3)) (e += ' ') += name;
    }
    add(e);
  }
  if (p.scalar_last) add(*p.scalar_last ? "quaternion x y z w" : "quaternion w x y z");
  if (p.row_vectors) {
    std::string m = p.column_major.value_or(false) ? "matrix column by column" : "matrix row by row";
    m += *p.row_vectors ? " for row vectors" : " for column vectors";
    add(m);
  }
  if (!p.frame.empty()) {
    std::string f = "frame ";
    f += p.frame;
    add(f);
  }
  return d;
}

}  // namespace orient
