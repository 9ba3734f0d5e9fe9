// The presets whose tools do not run here, against the formula each tool publishes, coded
// again in this file from the cited source (Unity's Quaternion.Euler documentation, Godot's
// Basis::from_euler, tf2's setRPY, the aerospace 3-2-1 sequence, Maya's transform node
// matrices, glTF's and OpenGL's column-major matrices). Blender, three.js and SciPy are
// checked against the tools themselves in tests/oracles. For each: 200 random rotations,
// then the gimbal-lock and half-turn cases, both ways.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/preset.hpp"
#include "core/representation.hpp"

using namespace orient;

namespace {

using M3 = std::array<std::array<double, 3>, 3>;  // [row][column]
constexpr double kTol = 1e-12;

M3 mul(const M3& a, const M3& b) {
  M3 r{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}
M3 transpose(const M3& a) {
  M3 r{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r[i][j] = a[j][i];
  return r;
}
// Turns by t about x, y, z acting on column vectors (Godot's xmat, ymat, zmat).
M3 rx(double t) { return {{{1, 0, 0}, {0, std::cos(t), -std::sin(t)}, {0, std::sin(t), std::cos(t)}}}; }
M3 ry(double t) { return {{{std::cos(t), 0, std::sin(t)}, {0, 1, 0}, {-std::sin(t), 0, std::cos(t)}}}; }
M3 rz(double t) { return {{{std::cos(t), -std::sin(t), 0}, {std::sin(t), std::cos(t), 0}, {0, 0, 1}}}; }

// Half-angle quaternions about x, y, z, and the Hamilton product.
Quat qx(double t) { return Quat(std::cos(t / 2), std::sin(t / 2), 0, 0); }
Quat qy(double t) { return Quat(std::cos(t / 2), 0, std::sin(t / 2), 0); }
Quat qz(double t) { return Quat(std::cos(t / 2), 0, 0, std::sin(t / 2)); }

// The matrix of a unit quaternion for column vectors (the lecture's formula, again).
M3 matrix_of(const Quat& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

std::vector<double> rows(const M3& m) {
  std::vector<double> v;
  for (const auto& r : m) v.insert(v.end(), r.begin(), r.end());
  return v;
}
std::vector<double> columns(const M3& m) { return rows(transpose(m)); }

// A preset's conventions in its own frame: a Convention with a frame decodes into the
// reference frame and encodes out of it, which a command does on both sides; here the
// tool's numbers are compared in the tool's own axes.
Convention preset(const char* name) {
  Convention c;
  apply_preset(*find_preset(name), c);
  c.frame.reset();
  return c;
}

std::vector<double> enc(Rep rep, const UnitQuat& q, const Convention& c) {
  std::vector<double> out;
  Notes notes;
  encode(rep, q, c, out, notes);
  return out;
}
UnitQuat dec(Rep rep, const std::vector<double>& v, const Convention& c) {
  Notes notes;
  return decode(rep, v, c, notes);
}

void same_rotation(const Quat& got, const Quat& want) {
  const double s = glm::dot(got, want) < 0 ? -1 : 1;
  CHECK(std::abs(s * got.w - want.w) < kTol);
  CHECK(std::abs(s * got.x - want.x) < kTol);
  CHECK(std::abs(s * got.y - want.y) < kTol);
  CHECK(std::abs(s * got.z - want.z) < kTol);
}
void same_values(const std::vector<double>& got, const std::vector<double>& want) {
  REQUIRE(got.size() == want.size());
  for (std::size_t n = 0; n < got.size(); ++n) CHECK(std::abs(got[n] - want[n]) < kTol);
}

// Three angles (radians) as a tool lists them: 200 random ones with the middle turn
// (`middle`, the index of the listed angle that is the sequence's middle one) within
// 90 degrees, then that angle at +-90 degrees (gimbal lock), then half turns.
std::vector<std::array<double, 3>> cases(int middle) {
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> any(-kPi, kPi), half(-kPi / 2, kPi / 2);
  std::vector<std::array<double, 3>> out;
  for (int n = 0; n < 200; ++n) {
    std::array<double, 3> a{any(rng), any(rng), any(rng)};
    a[static_cast<std::size_t>(middle)] = half(rng);
    out.push_back(a);
  }
  for (double lock : {kPi / 2, -kPi / 2}) {
    std::array<double, 3> a{0.3, -0.7, 1.1};
    a[static_cast<std::size_t>(middle)] = lock;
    out.push_back(a);
  }
  for (std::array<double, 3> a : {std::array<double, 3>{kPi, 0, 0}, {0, kPi, 0}, {0, 0, kPi}, {kPi, 0, kPi}}) {
    out.push_back(a);
  }
  return out;
}

// A preset's Euler angles both ways: decoding them is `rotation` of the angles, and the
// angles encoded from that rotation give it back.
template <class F>
void check_euler(const Convention& c, int middle, F rotation) {
  for (const auto& a : cases(middle)) {
    INFO("angles " << a[0] << " " << a[1] << " " << a[2]);
    const UnitQuat want = UnitQuat::assume(rotation(a[0], a[1], a[2]));
    same_rotation(dec(Rep::euler, {a[0], a[1], a[2]}, c), want);
    const std::vector<double> back = enc(Rep::euler, want, c);
    same_rotation(rotation(back[0], back[1], back[2]), want);
  }
}

Convention in_radians(Convention c) {
  c.unit = AngleUnit::radians;
  return c;
}

}  // namespace

TEST_CASE("preset unity: Quaternion.Euler(x, y, z) turns z about z, then x about x, then y about y") {
  // Unity Scripting Reference, Quaternion.Euler: "rotates z degrees around the z axis, x
  // degrees around the x axis, and y degrees around the y axis; applied in that order".
  const Convention c = in_radians(preset("unity"));
  check_euler(c, 0, [](double x, double y, double z) { return qy(y) * qx(x) * qz(z); });
  // x y z w, and the matrix row by row for column vectors: Ry Rx Rz.
  const UnitQuat q = UnitQuat::assume(qy(0.4) * qx(-1.2) * qz(2.5));
  same_values(enc(Rep::quat, q, c), {q->x, q->y, q->z, q->w});
  same_values(enc(Rep::mat, q, c), rows(mul(ry(0.4), mul(rx(-1.2), rz(2.5)))));
  same_rotation(dec(Rep::mat, rows(mul(ry(0.4), mul(rx(-1.2), rz(2.5)))), c), q);
}

TEST_CASE("preset unity: the issue's Quaternion.Euler(30, 45, 60)") {
  // In degrees, as Unity takes them: qy(45) qx(30) qz(60), and the value the issue gives
  // for Unity's result (x y z w).
  const Convention c = preset("unity");
  const double r = kPi / 180;
  const Quat want = qy(45 * r) * qx(30 * r) * qz(60 * r);
  const std::vector<double> got = enc(Rep::quat, dec(Rep::euler, {30, 45, 60}, c), c);
  same_values(got, {want.x, want.y, want.z, want.w});
  same_values(got, {0.39190383732912004, 0.2005621211465751, 0.360423405650356, 0.8223631719059994});
}

// Unreal Engine 4.27, Runtime/Core/Private/Math/UnrealMath.cpp (read in a public mirror):
// FRotator::Quaternion() term by term, in half angles of (Pitch, Yaw, Roll) in degrees.
Quat unreal_quaternion(double pitch, double yaw, double roll) {
  const double h = kPi / 360;
  const double sp = std::sin(pitch * h), cp = std::cos(pitch * h), sy = std::sin(yaw * h),
               cy = std::cos(yaw * h), sr = std::sin(roll * h), cr = std::cos(roll * h);
  return Quat(cr * cp * cy + sr * sp * sy,    // W
              cr * sp * sy - sr * cp * cy,    // X
              -cr * sp * cy - sr * cp * sy,   // Y
              cr * cp * sy - sr * sp * cy);   // Z
}

TEST_CASE("preset unreal: FRotator(pitch, yaw, roll) is FRotator::Quaternion() both ways") {
  const Convention c = preset("unreal");
  std::mt19937_64 rng(27);
  std::uniform_real_distribution<double> any(-180, 180), half(-90, 90);
  for (int n = 0; n < 300; ++n) {
    const double pitch = half(rng), yaw = any(rng), roll = any(rng);
    INFO("FRotator(" << pitch << ", " << yaw << ", " << roll << ")");
    const UnitQuat want = UnitQuat::assume(unreal_quaternion(pitch, yaw, roll));
    same_rotation(dec(Rep::euler, {pitch, yaw, roll}, c), want);
    // Written back as FQuat::Rotator() gives them (away from its pitch = +-90 branch):
    // the same three angles, in the same places.
    same_values(enc(Rep::euler, want, c), {pitch, yaw, roll});
    const std::vector<double> q = enc(Rep::quat, want, c);  // FQuat(X, Y, Z, W)
    same_rotation(Quat(q[3], q[0], q[1], q[2]), want);
  }
  CHECK(field_names(Rep::euler, c, 3) == std::vector<std::string>{"pitch", "yaw", "roll"});
}

TEST_CASE("preset unreal: FQuat::Rotator() on quaternions, and FQuat::ToMatrix() for row vectors") {
  const Convention c = preset("unreal");
  std::mt19937_64 rng(28);
  std::normal_distribution<double> g;
  for (int n = 0; n < 300; ++n) {
    const UnitQuat q = UnitQuat::assume(glm::normalize(Quat(g(rng), g(rng), g(rng), g(rng))));
    const double w = q->w, x = q->x, y = q->y, z = q->z, d = 180 / kPi;
    // FQuat::Rotator(), its general branch: SingularityTest = Z*X - W*Y.
    const double test = z * x - w * y;
    if (std::abs(test) < 0.49) {
      same_values(enc(Rep::euler, q, c), {std::asin(2 * test) * d,
                                          std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)) * d,
                                          std::atan2(-2 * (w * x + y * z), 1 - 2 * (x * x + y * y)) * d});
    }
    // FQuat::ToMatrix: R.M[row][column], rows the turned X, Y and Z axes (v' = v M).
    const std::vector<double> m = {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y),
                                   2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x),
                                   2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
    same_values(enc(Rep::mat, q, c), m);
    same_rotation(dec(Rep::mat, m, c), q);
  }
}

TEST_CASE("preset unreal: Blender's yaw to the left is Unreal's yaw of -90 (left-handed, X forward)") {
  // Blender (LBU: an asset's left +x, back +y, up +z, right-handed; it faces -y) turning
  // 90 degrees about up takes its front (-y) to its left (+x); Unreal (FRU, left-handed,
  // yaw turns X toward Y: front to right) calls that -90.
  Convention blender, unreal;
  apply_preset(*find_preset("blender"), blender);
  apply_preset(*find_preset("unreal"), unreal);
  const UnitQuat q = dec(Rep::euler, {0, 0, 90}, blender);
  same_values(enc(Rep::euler, q, unreal), {0, -90, 0});
  // Blender's +30 about x (the asset's left) takes back (+y) toward up: its front down,
  // nose down, which Unreal's FRotator::Vector() = (cp cy, cp sy, sp) calls pitch -30.
  same_values(enc(Rep::euler, dec(Rep::euler, {30, 0, 0}, blender), unreal), {-30, 0, 0});
  // Blender's +30 about y (the asset's back) takes up toward its left and its left down:
  // the right-handed turn by +30 about Unreal's X (front), which the formula's X = -SR
  // (roll alone) calls roll -30.
  same_values(enc(Rep::euler, dec(Rep::euler, {0, 30, 0}, blender), unreal), {0, 0, -30});
}

TEST_CASE("preset godot: Basis::from_euler in the default order YXZ is ymat * xmat * zmat") {
  // Godot core/math/basis.cpp: case EulerOrder::YXZ: *this = ymat * xmat * zmat; a Basis
  // lists its columns (x, y and z axes), and Quaternion is x y z w.
  const Convention c = in_radians(preset("godot"));
  check_euler(c, 0, [](double x, double y, double z) { return qy(y) * qx(x) * qz(z); });
  const M3 basis = mul(ry(-0.3), mul(rx(0.8), rz(1.9)));
  const UnitQuat q = dec(Rep::euler, {0.8, -0.3, 1.9}, c);
  same_values(enc(Rep::mat, q, c), columns(basis));
  same_rotation(dec(Rep::mat, columns(basis), c), q);
  same_values(enc(Rep::quat, q, c), {q->x, q->y, q->z, q->w});
}

TEST_CASE("preset ros: tf2 setRPY(roll, pitch, yaw), fixed axes x, y, z") {
  // tf2 LinearMath/Quaternion.h, setRPY, term by term (x y z w).
  auto set_rpy = [](double roll, double pitch, double yaw) {
    const double sr = std::sin(roll / 2), cr = std::cos(roll / 2), sp = std::sin(pitch / 2),
                 cp = std::cos(pitch / 2), sy = std::sin(yaw / 2), cy = std::cos(yaw / 2);
    return Quat(cr * cp * cy + sr * sp * sy,   // w
                sr * cp * cy - cr * sp * sy,   // x
                cr * sp * cy + sr * cp * sy,   // y
                cr * cp * sy - sr * sp * cy);  // z
  };
  const Convention c = in_radians(preset("ros"));
  check_euler(c, 1, set_rpy);
  const UnitQuat q = UnitQuat::assume(set_rpy(0.1, 0.2, 0.3));
  same_values(enc(Rep::quat, q, c), {q->x, q->y, q->z, q->w});
  CHECK(field_names(Rep::euler, c, 3) == std::vector<std::string>{"roll", "pitch", "yaw"});
}

TEST_CASE("preset aerospace: yaw, pitch, roll, R = Rz(yaw) Ry(pitch) Rx(roll), body to NED") {
  const Convention c = in_radians(preset("aerospace"));
  check_euler(c, 1, [](double yaw, double pitch, double roll) { return qz(yaw) * qy(pitch) * qx(roll); });
  const UnitQuat q = dec(Rep::euler, {0.5, -0.2, 0.1}, c);
  same_values(enc(Rep::mat, q, c), rows(mul(rz(0.5), mul(ry(-0.2), rx(0.1)))));
  same_values(enc(Rep::quat, q, c), {q->w, q->x, q->y, q->z});
  CHECK(field_names(Rep::euler, c, 3) == std::vector<std::string>{"yaw", "pitch", "roll"});
}

TEST_CASE("preset maya: rotate order xyz, matrices post-multiplied (p' = p M)") {
  // Maya's transform node reference: for row vectors RX = |1 0 0; 0 cx sx; 0 -sx cx|, ...
  // and R = RX * RY * RZ for rotate order xyz; MQuaternion is x y z w.
  auto rx_row = [](double t) { return transpose(rx(t)); };
  auto ry_row = [](double t) { return transpose(ry(t)); };
  auto rz_row = [](double t) { return transpose(rz(t)); };
  const Convention c = in_radians(preset("maya"));
  check_euler(c, 1, [](double x, double y, double z) { return qz(z) * qy(y) * qx(x); });
  const UnitQuat q = dec(Rep::euler, {0.7, 0.2, -2.1}, c);
  const M3 m = mul(rx_row(0.7), mul(ry_row(0.2), rz_row(-2.1)));
  same_values(enc(Rep::mat, q, c), rows(m));
  same_rotation(dec(Rep::mat, rows(m), c), q);
  same_values(enc(Rep::quat, q, c), {q->x, q->y, q->z, q->w});
}

TEST_CASE("presets gltf and opengl: matrices column by column for column vectors") {
  // glTF 2.0: node.matrix column-major, node.rotation x y z w; OpenGL: glUniformMatrix
  // with transpose GL_FALSE reads columns.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  for (const char* name : {"gltf", "opengl"}) {
    const Convention c = preset(name);
    for (int n = 0; n < 200; ++n) {
      const UnitQuat q =
          UnitQuat::assume(glm::normalize(Quat(g(rng), g(rng), g(rng), n < 10 ? 0 : g(rng))));
      same_values(enc(Rep::mat, q, c), columns(matrix_of(q)));
      same_rotation(dec(Rep::mat, columns(matrix_of(q)), c), q);
    }
  }
  const UnitQuat q = UnitQuat::assume(Quat(0.5, 0.5, -0.5, 0.5));
  same_values(enc(Rep::quat, q, preset("gltf")), {0.5, -0.5, 0.5, 0.5});
}

TEST_CASE("presets: what each sets, in words, and names found in any case") {
  CHECK(describe_preset(*find_preset("unity")) ==
        "euler zxy listed x y z, quaternion x y z w, matrix row by row for column vectors, frame RUF");
  CHECK(describe_preset(*find_preset("opengl")) == "matrix column by column for column vectors, frame LUF");
  CHECK(find_preset("Blender") == find_preset("blender"));
  CHECK(find_preset("houdini") == nullptr);
  CHECK(describe_preset(*find_preset("unreal")) ==
        "euler ZYX listed y z x, the angles about x and y negated, named pitch yaw roll, quaternion x y z w, "
        "matrix row by row for row vectors, frame FRU");
  for (const Preset& p : presets()) {
    Convention c;
    apply_preset(p, c);  // every order and frame in the table parses
    CHECK((p.frame.empty() || c.frame.has_value()));
    if (!p.order.empty()) CHECK(c.order.name() == p.order);
  }
}
