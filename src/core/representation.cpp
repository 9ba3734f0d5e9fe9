#include "core/representation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/axis_angle.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/libm.hpp"
#include "core/matrix.hpp"
#include "core/quaternion.hpp"

namespace orient {

namespace {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

const char* unit_name(AngleUnit unit) {
  return unit == AngleUnit::degrees ? "degrees" : "radians";
}

double from_radians(double a, AngleUnit unit) {
  return unit == AngleUnit::degrees ? a * (180 / kPi) : a;
}

Convention flipped_unit(const Convention& conv) {
  Convention c = conv;
  c.unit = conv.unit == AngleUnit::degrees ? AngleUnit::radians : AngleUnit::degrees;
  return c;
}

// Position of matrix entry (row, col) in the list of n x n values.
std::size_t matrix_index(int row, int col, int n, const Convention& conv) {
  // --row-vectors lists the transpose; --column-major lists columns first. Both at once
  // cancel out, which is why OpenGL's column-major memory of a column-vector matrix reads
  // as the row-major text of the row-vector matrix.
  const bool by_columns = conv.column_major != conv.row_vectors;
  return static_cast<std::size_t>(by_columns ? col * n + row : row * n + col);
}

// Where entry (row, col) of a pose's 4x4 H = [R t; 0 1] (for column vectors) is listed
// among `count` values: all 16, or the 12 of [R|t] (for row vectors, its transpose 4x3).
std::size_t pose_index(int row, int col, std::size_t count, const Convention& conv) {
  if (count == 16) return matrix_index(row, col, 4, conv);
  const bool by_columns = conv.column_major != conv.row_vectors;
  return static_cast<std::size_t>(by_columns ? col * 3 + row : row * 4 + col);
}

// The name of entry (row, col) of H as listed: m<row><col> of the matrix written, which
// for row vectors is the transpose.
std::string pose_entry_name(int row, int col, const Convention& conv) {
  std::string name = "m";
  name.append(std::to_string((conv.row_vectors ? col : row) + 1))
      .append(std::to_string((conv.row_vectors ? row : col) + 1));
  return name;
}

// ---- Euler angles: three angles in sequence order (or listed by axis) ----

constexpr char kAxisLetter[3] = {'x', 'y', 'z'};

// The axis of the angle listed n-th.
std::size_t listed_axis(const Convention& c, std::size_t n) {
  return static_cast<std::size_t>(c.xyz_angles ? c.listed_axes[n] : c.order.axes[n]);
}

// "the angles about x and y": those listed negated.
std::string negated_words(const Convention& c) {
  std::string s = "the angles about";
  const char* sep = " ";
  for (std::size_t k = 0; k < 3; ++k) {
    if ((c.negated_axes >> k & 1U) == 0) continue;
    (s += sep) += kAxisLetter[k];
    sep = " and ";
  }
  return s;
}

void euler_unlist(std::span<const double> v, const Convention& c, double* e) {
  for (std::size_t n = 0; n < 3; ++n) {
    const EulerSlot s = euler_slot(c, n);
    e[n] = s.sign * v[s.at];
  }
}
void euler_list(const double* e, const Convention& c, double* v) {
  for (std::size_t n = 0; n < 3; ++n) {
    const EulerSlot s = euler_slot(c, n);
    v[s.at] = s.sign * e[n];
  }
}
bool euler_as_own(const Convention& c) {
  return !c.xyz_angles && c.negated_axes == 0;
}
UnitQuat euler_decode(const double* e, const Convention& c, Notes&) {
  return euler_to_quat(c.order, Vec3(e[0], e[1], e[2]), c.unit);
}
void euler_encode(const UnitQuat& q, const Convention& c, double* e, Notes& notes) {
  const EulerAngles a = quat_to_euler(c.order, q);
  notes.gimbal_lock = notes.gimbal_lock || a.gimbal_lock;
  for (int n = 0; n < 3; ++n) e[n] = from_radians(a.angles[n], c.unit);
}
std::vector<std::string> euler_names(const Convention& c, std::size_t) {
  if (c.rpy_names && !c.order.proper()) {
    static const char* const kByAxis[3] = {"roll", "pitch", "yaw"};
    std::vector<std::string> names;
    for (std::size_t n = 0; n < 3; ++n) {  // the angle listed n-th is about this axis
      names.emplace_back(kByAxis[listed_axis(c, n)]);
    }
    return names;
  }
  if (!c.xyz_angles) return {"alpha", "beta", "gamma"};
  std::vector<std::string> names;
  for (std::size_t n = 0; n < 3; ++n) names.emplace_back(1, kAxisLetter[listed_axis(c, n)]);
  return names;
}
std::vector<std::vector<std::string>> euler_families(const Convention& c) {
  if (c.order.proper()) return {};
  static const char* const kAngle[2][3] = {{"roll", "pitch", "yaw"}, {"rx", "ry", "rz"}};
  std::vector<std::vector<std::string>> f(2);
  for (std::size_t n = 0; n < 3; ++n) {  // the angle listed n-th is about this axis
    const std::size_t k = listed_axis(c, n);
    f[0].emplace_back(kAngle[0][k]);
    f[1].emplace_back(kAngle[1][k]);
  }
  return f;
}
std::string euler_describe(const Convention& c) {
  const std::string listing = euler_listing_words(c);
  return "3 angles in " + std::string(unit_name(c.unit)) + " (" + c.order.name() +
         (listing.empty() ? "" : ", " + listing) + ")";
}
std::string euler_label(const Convention& c) {
  const std::string listing = euler_listing_words(c);
  return "euler (" + c.order.name() + (listing.empty() ? "" : ", " + listing) + ", " + unit_name(c.unit) + ")";
}
void euler_scales(const Convention& c, std::vector<Scale>& s) {
  s.insert(s.end(), 3, Scale{Scale::Kind::fixed, half_turn(c.unit), true});
}
std::vector<Misreading> euler_misreadings(std::span<const double> v, const Convention& conv) {
  std::vector<Misreading> m;
  const std::vector<double> given(v.begin(), v.end());
  m.push_back({conv.unit == AngleUnit::degrees ? "radians read as degrees" : "degrees read as radians",
               flipped_unit(conv), given});
  Convention c = conv;
  c.order.intrinsic = !conv.order.intrinsic;
  m.push_back({"intrinsic and extrinsic swapped: --order " + c.order.name(), c, given});
  m.push_back({"the angles in reverse order", conv, {v[2], v[1], v[0]}});
  if (conv.negated_axes != 0) {  // a left-handed tool's turns (Unreal's pitch and roll)
    c = conv;
    c.negated_axes = 0;
    m.push_back({negated_words(conv) + " given right-handed, which this convention turns the other way", c, given});
  }
  for (const EulerOrder& o : all_euler_orders()) {
    if (o == conv.order || (o.axes == conv.order.axes)) continue;
    c = conv;
    c.order = o;
    m.push_back({"another Euler sequence: --order " + o.name(), c, given});
  }
  return m;
}
double euler_rounding(double half, const Convention& c) {  // three angles, each off by half its unit
  return 3 * half * (c.unit == AngleUnit::degrees ? kPi / 180 : 1);
}

// ---- quaternions: w x y z (x y z w with --scalar-last) ----

void quat_unlist(std::span<const double> v, const Convention& c, double* q) {
  if (c.scalar_last) {
    q[0] = v[3];
    q[1] = v[0];
    q[2] = v[1];
    q[3] = v[2];
  } else {
    std::copy_n(v.begin(), 4, q);
  }
}
void quat_list(const double* q, const Convention& c, double* v) {
  Quat r(q[0], q[1], q[2], q[3]);
  if (c.canonical) r = canonical(r);
  const double out[4] = {r.w, r.x, r.y, r.z};
  if (c.scalar_last) {
    v[0] = out[1];
    v[1] = out[2];
    v[2] = out[3];
    v[3] = out[0];
  } else {
    std::copy_n(out, 4, v);
  }
}
bool quat_as_own(const Convention& c) {
  return !c.scalar_last && !c.canonical;
}
UnitQuat quat_decode(const double* v, const Convention&, Notes& notes) {
  const Quat q(v[0], v[1], v[2], v[3]);
  notes.quat_norm = norm(q);
  return normalize(q);
}
void quat_encode(const UnitQuat& q, const Convention&, double* v, Notes&) {
  v[0] = q->w;
  v[1] = q->x;
  v[2] = q->y;
  v[3] = q->z;
}
std::vector<std::string> quat_names(const Convention& c, std::size_t) {
  return c.scalar_last ? std::vector<std::string>{"x", "y", "z", "w"} : std::vector<std::string>{"w", "x", "y", "z"};
}
std::vector<std::vector<std::string>> quat_families(const Convention& c) {
  std::vector<std::string> q;
  for (const std::string& n : quat_names(c, 4)) q.push_back("q" + n);
  return {q};
}
std::string quat_describe(const Convention& c) {
  return c.scalar_last ? "4 values (x y z w)" : "4 values (w x y z)";
}
std::string quat_label(const Convention& c) {
  return c.scalar_last ? "quaternion (x y z w)" : "quaternion (w x y z)";
}
void quat_scales(const Convention&, std::vector<Scale>& s) {
  s.insert(s.end(), 4, Scale{Scale::Kind::fixed, 1.0});
}
std::vector<Misreading> quat_misreadings(std::span<const double> v, const Convention& conv) {
  Convention c = conv;
  c.scalar_last = !conv.scalar_last;
  return {{conv.scalar_last ? "scalar-first (w x y z) read as scalar-last (x y z w)"
                            : "scalar-last (x y z w) read as scalar-first (w x y z)",
           c, std::vector<double>(v.begin(), v.end())}};
}
double quat_rounding(double half, const Convention&) {
  return 4 * half;  // four components off by half: |dq| <= 2 half, the angle at most 2 |dq|
}

// ---- matrices: 9 (or 16) entries, row by row for column vectors ----

UnitQuat matrix_to_unit_quat(const Mat3& raw, Notes& notes) {
  const double det = glm::determinant(raw);
  if (det < 0) {
    throw InvalidValue("matrix is a reflection, not a rotation: determinant " + number_text(det));
  }
  const double err = orthogonality_error(raw);
  if (err > kOrthogonalityLimit || !(det > 0)) {
    throw InvalidValue("matrix is far from orthogonal: max |M^T M - I| is " + number_text(err) +
                       ", determinant " + number_text(det));
  }
  notes.orthogonality_error = err;
  const Mat3 m = err > kOrthogonalEpsilon ? nearest_rotation(raw) : raw;
  return normalize(mat_to_quat(m));
}

void mat_unlist(std::span<const double> v, const Convention& c, double* m) {
  const Mat3 r = matrix_from_values(v, c);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i * 3 + j] = element(r, i, j);
  }
}
void mat_list(const double* m, const Convention& c, double* v) {
  const int n = c.homogeneous ? 4 : 3;
  for (int r = 0; r < n; ++r) {
    for (int k = 0; k < n; ++k) {
      v[matrix_index(r, k, n, c)] = (r < 3 && k < 3) ? m[r * 3 + k] : (r == k ? 1.0 : 0.0);
    }
  }
}
bool mat_as_own(const Convention& c) {
  return !c.homogeneous && !c.row_vectors && !c.column_major;
}
UnitQuat mat_decode(const double* v, const Convention&, Notes& notes) {
  Mat3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) element(m, i, j) = v[i * 3 + j];
  }
  return matrix_to_unit_quat(m, notes);
}
void mat_encode(const UnitQuat& q, const Convention&, double* v, Notes&) {
  const Mat3 m = quat_to_mat(q);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) v[i * 3 + j] = element(m, i, j);
  }
}
std::vector<std::string> mat_names(const Convention& c, std::size_t count) {
  const int n = count == 16 ? 4 : 3;
  std::vector<std::string> names;
  for (int a = 1; a <= n; ++a) {
    for (int b = 1; b <= n; ++b) {
      const int row = c.column_major ? b : a, col = c.column_major ? a : b;
      // (Built by append: GCC 12 at -O3 warns falsely, -Wrestrict, on "m" + string.)
      std::string name = "m";
      name.append(std::to_string(row)).append(std::to_string(col));
      names.push_back(std::move(name));
    }
  }
  return names;
}
std::vector<std::vector<std::string>> no_families(const Convention&) {
  return {};
}
std::string mat_describe(const Convention&) {
  return "9 or 16 matrix entries";
}
std::string mat_label(const Convention& c) {
  return std::string("matrix (") + (c.column_major != c.row_vectors ? "by columns" : "by rows") +
         (c.row_vectors ? ", P' = P M)" : ", p' = M p)");
}
void mat_scales(const Convention& c, std::vector<Scale>& s) {
  s.insert(s.end(), c.homogeneous ? 16 : 9, Scale{Scale::Kind::fixed, 1.0});
}
std::vector<Misreading> mat_misreadings(std::span<const double> v, const Convention& conv) {
  Convention c = conv;
  c.row_vectors = !conv.row_vectors;
  return {{"the matrix transposed: row-vector (P' = P M) versus column-vector (p' = M p) "
           "convention, or column-major (OpenGL) memory order",
           c, std::vector<double>(v.begin(), v.end())}};
}
double mat_rounding(double half, const Convention&) {
  // Nine entries: |dM|_F <= 3 half; projection keeps the skew part, and a rotation by a
  // small angle a is sqrt(2) a from the identity in the Frobenius norm.
  return 3 * half / std::sqrt(2.0);
}

// ---- axis-angle: ax ay az angle ----

void copy_unlist(std::span<const double> v, const Convention&, double* out) {
  std::copy(v.begin(), v.end(), out);
}
void axis_list(const double* a, const Convention&, double* v) {
  std::copy_n(a, 4, v);
}
bool always_own(const Convention&) {
  return true;
}
UnitQuat axis_decode(const double* v, const Convention& c, Notes&) {
  return axis_angle_to_quat(Vec3(v[0], v[1], v[2]), v[3], c.unit);
}
void axis_encode(const UnitQuat& q, const Convention& c, double* v, Notes&) {
  const AxisAngle a = quat_to_axis_angle(q);
  v[0] = a.axis.x;
  v[1] = a.axis.y;
  v[2] = a.axis.z;
  v[3] = from_radians(a.angle, c.unit);
}
std::vector<std::string> axis_names(const Convention&, std::size_t) {
  return {"ax", "ay", "az", "angle"};
}
std::string axis_describe(const Convention& c) {
  return "4 values (ax ay az angle in " + std::string(unit_name(c.unit)) + ")";
}
std::string axis_label(const Convention& c) {
  return "axis-angle (x y z angle, " + std::string(unit_name(c.unit)) + ")";
}
void axis_scales(const Convention& c, std::vector<Scale>& s) {
  const Scale unit{Scale::Kind::fixed, 1.0};
  s.insert(s.end(), {unit, unit, unit, Scale{Scale::Kind::fixed, half_turn(c.unit)}});
}
std::vector<Misreading> axis_misreadings(std::span<const double> v, const Convention& conv) {
  return {{conv.unit == AngleUnit::degrees ? "the angle in radians read as degrees" : "the angle in degrees read as radians",
           flipped_unit(conv), std::vector<double>(v.begin(), v.end())}};
}
double axis_rounding(double half, const Convention& c) {
  // The angle off by half, the direction of a unit axis by up to sqrt(3) half.
  return half * (c.unit == AngleUnit::degrees ? kPi / 180 : 1) + kPi * std::sqrt(3.0) * half;
}

// ---- rotation vectors: rx ry rz, radians always ----

void rotvec_list(const double* r, const Convention&, double* v) {
  std::copy_n(r, 3, v);
}
UnitQuat rotvec_decode(const double* v, const Convention&, Notes&) {
  return rotvec_to_quat(Vec3(v[0], v[1], v[2]));
}
void rotvec_encode(const UnitQuat& q, const Convention&, double* v, Notes&) {
  const Vec3 r = quat_to_rotvec(q);
  v[0] = r.x;
  v[1] = r.y;
  v[2] = r.z;
}
std::vector<std::string> rotvec_names(const Convention&, std::size_t) {
  return {"rx", "ry", "rz"};
}
std::vector<std::vector<std::string>> rotvec_families(const Convention&) {
  return {{"rvx", "rvy", "rvz"}};
}
std::string rotvec_describe(const Convention&) {
  return "3 values (rx ry rz, radians)";
}
std::string rotvec_label(const Convention&) {
  return "rotation vector (radians)";
}
void rotvec_scales(const Convention&, std::vector<Scale>& s) {
  s.insert(s.end(), 3, Scale{Scale::Kind::fixed, kPi});
}
std::vector<Misreading> no_misreadings(std::span<const double>, const Convention&) {
  return {};
}
double rotvec_rounding(double half, const Convention&) {
  return std::sqrt(3.0) * half;
}

// ---- modified Rodrigues parameters: p = u tan(theta/4), written shortest (|p| <= 1) ----

UnitQuat mrp_decode(const double* v, const Convention&, Notes&) {
  return mrp_to_quat(Vec3(v[0], v[1], v[2]));
}
void mrp_encode(const UnitQuat& q, const Convention&, double* v, Notes&) {
  const Vec3 p = quat_to_mrp(q);
  v[0] = p.x;
  v[1] = p.y;
  v[2] = p.z;
}
std::vector<std::string> mrp_names(const Convention&, std::size_t) {
  return {"mrp_x", "mrp_y", "mrp_z"};
}
std::vector<std::vector<std::string>> mrp_families(const Convention&) {
  return {{"mrp1", "mrp2", "mrp3"}, {"sigma1", "sigma2", "sigma3"}};
}
std::string mrp_describe(const Convention&) {
  return "3 values (modified Rodrigues parameters p = axis tan(angle/4))";
}
std::string mrp_label(const Convention&) {
  return "modified Rodrigues parameters";
}
void mrp_scales(const Convention&, std::vector<Scale>& s) {
  s.insert(s.end(), 3, Scale{Scale::Kind::fixed, 1.0});
}
double mrp_rounding(double half, const Convention&) {
  // The angle is 4 atan |p|: d(angle)/d|p| <= 4; the direction moves less than that.
  return 4 * std::sqrt(3.0) * half;
}

// ---- all: every representation in turn (written, never read) ----

std::vector<std::string> all_names(const Convention& c, std::size_t count);
std::string all_describe(const Convention&) {
  return "every representation";
}
std::string all_label(const Convention&) {
  return "every representation";
}
void all_scales(const Convention& c, std::vector<Scale>& s);
double no_rounding(double, const Convention&) {
  return 0;
}

constexpr std::size_t kThree[] = {3};
constexpr std::size_t kFour[] = {4};
constexpr std::size_t kMatrix[] = {9, 16};

// The table of the representations read, one row per Rep in the enum's order (checked
// below). Its order is the order of help and of the <a>2<b> commands. Every count that
// follows from a row (all's, a pose's) is computed from the rows, never typed.
constexpr RepInfo kRead[] = {
    {.rep = Rep::euler, .name = "euler", .title = "Euler angles", .counts = kThree, .canonical_count = 3,
     .matrix = false, .equivalence = Equivalence::turns, .constraint = Constraint::none,
     .unlist = euler_unlist, .list = euler_list, .as_own = euler_as_own, .decode = euler_decode,
     .encode = euler_encode, .names = euler_names, .families = euler_families, .describe = euler_describe,
     .label = euler_label, .scales = euler_scales, .uses_order = true, .uses_unit = true,
     .uses_scalar_order = false, .misreadings = euler_misreadings, .rounding_radians = euler_rounding,
     .example = "0 0 90"},
    {.rep = Rep::quat, .name = "quat", .title = "unit quaternions", .counts = kFour, .canonical_count = 4,
     .matrix = false, .equivalence = Equivalence::sign, .constraint = Constraint::unit_norm,
     .unlist = quat_unlist, .list = quat_list, .as_own = quat_as_own, .decode = quat_decode,
     .encode = quat_encode, .names = quat_names, .families = quat_families, .describe = quat_describe,
     .label = quat_label, .scales = quat_scales, .uses_order = false, .uses_unit = false,
     .uses_scalar_order = true, .misreadings = quat_misreadings, .rounding_radians = quat_rounding,
     .example = "0.7071067811865476 0 0 0.7071067811865476"},
    {.rep = Rep::mat, .name = "mat", .title = "rotation matrices", .counts = kMatrix, .canonical_count = 9,
     .matrix = true, .equivalence = Equivalence::none, .constraint = Constraint::orthogonal,
     .unlist = mat_unlist, .list = mat_list, .as_own = mat_as_own, .decode = mat_decode,
     .encode = mat_encode, .names = mat_names, .families = no_families, .describe = mat_describe,
     .label = mat_label, .scales = mat_scales, .uses_order = false, .uses_unit = false,
     .uses_scalar_order = false, .misreadings = mat_misreadings, .rounding_radians = mat_rounding,
     .example = "0 -1 0  1 0 0  0 0 1"},
    {.rep = Rep::axis, .name = "axis", .title = "axis-angle", .counts = kFour, .canonical_count = 4,
     .matrix = false, .equivalence = Equivalence::axis_turns, .constraint = Constraint::none,
     .unlist = copy_unlist, .list = axis_list, .as_own = always_own, .decode = axis_decode,
     .encode = axis_encode, .names = axis_names, .families = no_families, .describe = axis_describe,
     .label = axis_label, .scales = axis_scales, .uses_order = false, .uses_unit = true,
     .uses_scalar_order = false, .misreadings = axis_misreadings, .rounding_radians = axis_rounding,
     .example = "0 0 1 90"},
    {.rep = Rep::rotvec, .name = "rotvec", .title = "rotation vectors", .counts = kThree, .canonical_count = 3,
     .matrix = false, .equivalence = Equivalence::reversed_vector, .constraint = Constraint::none,
     .unlist = copy_unlist, .list = rotvec_list, .as_own = always_own, .decode = rotvec_decode,
     .encode = rotvec_encode, .names = rotvec_names, .families = rotvec_families, .describe = rotvec_describe,
     .label = rotvec_label, .scales = rotvec_scales, .uses_order = false, .uses_unit = false,
     .uses_scalar_order = false, .misreadings = no_misreadings, .rounding_radians = rotvec_rounding,
     .example = "0 0 1.5707963267948966"},
    {.rep = Rep::mrp, .name = "mrp", .title = "modified Rodrigues parameters", .counts = kThree,
     .canonical_count = 3, .matrix = false, .equivalence = Equivalence::shadow, .constraint = Constraint::none,
     .unlist = copy_unlist, .list = rotvec_list, .as_own = always_own, .decode = mrp_decode,
     .encode = mrp_encode, .names = mrp_names, .families = mrp_families, .describe = mrp_describe,
     .label = mrp_label, .scales = mrp_scales, .uses_order = false, .uses_unit = false,
     .uses_scalar_order = false, .misreadings = no_misreadings, .rounding_radians = mrp_rounding,
     .example = "0 0 0.41421356237309503"},
};

// all's counts: its parts' counts added up, each part 3x3 or, with --4x4, as it writes that.
constexpr std::array<std::size_t, 2> all_counts() {
  std::array<std::size_t, 2> n{};
  for (Rep part : kAllParts) {
    const std::span<const std::size_t> c = kRead[static_cast<std::size_t>(part)].counts;
    n[0] += c.front();
    n[1] += c.back();
  }
  return n;
}
constexpr std::array<std::size_t, 2> kAll = all_counts();

constexpr std::size_t kReadable = std::size(kRead);
constexpr std::size_t kRepCount = static_cast<std::size_t>(Rep::all) + 1;
static_assert(kReadable + 1 == kRepCount, "one row per representation read, then all");

constexpr std::array<RepInfo, kRepCount> make_table() {
  std::array<RepInfo, kRepCount> t{};
  for (std::size_t k = 0; k < kReadable; ++k) t[k] = kRead[k];
  t[kReadable] = RepInfo{
      .rep = Rep::all, .name = "all", .title = "every representation", .counts = kAll, .canonical_count = 0,
      .matrix = false, .equivalence = Equivalence::none, .constraint = Constraint::none, .unlist = nullptr,
      .list = nullptr, .as_own = nullptr, .decode = nullptr, .encode = nullptr, .names = all_names,
      .families = no_families, .describe = all_describe, .label = all_label, .scales = all_scales,
      .uses_order = false, .uses_unit = false, .uses_scalar_order = false, .misreadings = no_misreadings,
      .rounding_radians = no_rounding, .example = ""};
  return t;
}
constexpr std::array<RepInfo, kRepCount> kReps = make_table();

constexpr bool rows_in_enum_order() {
  for (std::size_t k = 0; k < kRepCount; ++k) {
    if (kReps[k].rep != static_cast<Rep>(k)) return false;
  }
  return true;
}
static_assert(rows_in_enum_order(), "info(rep) indexes the table by the enum: the rows in its order");

// A pose's counts, from each row's: the translation's three values, then the rotation's;
// a matrix's [R|t] is its 3x3 and a column (12), and its 4x4 holds the translation already.
struct PoseCounts {
  std::array<std::size_t, 2> n{};
  std::size_t size = 0;
};
constexpr std::array<PoseCounts, kRepCount> pose_counts() {
  std::array<PoseCounts, kRepCount> p{};
  for (std::size_t k = 0; k < kRepCount; ++k) {
    const RepInfo& r = kReps[k];
    p[k].size = r.counts.size();
    for (std::size_t j = 0; j < r.counts.size(); ++j) {
      p[k].n[j] = r.matrix && r.counts[j] == 16 ? 16 : r.counts[j] + 3;
    }
  }
  return p;
}
constexpr std::array<PoseCounts, kRepCount> kPoseCounts = pose_counts();
static_assert(kPoseCounts[static_cast<std::size_t>(Rep::mat)].n[0] == 12, "[R|t]: 3x4");

std::vector<std::string> all_names(const Convention& conv, std::size_t count) {
  // Each part's names; Euler's x y z renamed apart from the quaternion's.
  std::vector<std::string> names;
  for (Rep part : kAllParts) {
    const std::span<const std::size_t> c = value_counts(part);
    const std::size_t n = count == kAll[1] ? c.back() : c.front();
    for (std::string name : info(part).names(conv, n)) {
      names.push_back(part == Rep::euler && conv.xyz_angles ? "euler_" + name : name);
    }
  }
  return names;
}

void all_scales(const Convention& c, std::vector<Scale>& s) {
  for (Rep part : kAllParts) info(part).scales(c, s);
}

Convention without_pose(const Convention& conv) {
  Convention c = conv;
  c.pose = false;
  return c;
}

[[noreturn]] void refuse_values(const RepInfo& r, std::span<const double> v, const Convention& conv) {
  if (std::find(r.counts.begin(), r.counts.end(), v.size()) == r.counts.end()) {
    throw InvalidValue("expected " + r.describe(conv) + " for " + std::string(r.name) + ", found " +
                       std::to_string(v.size()));
  }
  for (std::size_t n = 0; n < v.size(); ++n) {
    if (!std::isfinite(v[n])) {
      throw InvalidValue("not a finite number: " + number_text(v[n]), static_cast<int>(n));
    }
  }
  throw InvalidValue("invalid values");  // (not reached: check_values found one of the two)
}

// Precondition of decode: a count the representation takes, every value finite. (The hot
// path: one test a value, |x| <= the largest double, which a NaN fails too; a loop that
// stops early, as GCC does not vectorise: for three or four values the vector loop's
// set-up costs more than the loop.)
inline void check_values(const RepInfo& r, std::span<const double> v, const Convention& conv) {
  bool count = false;
  for (std::size_t c : r.counts) count = count || c == v.size();
  if (!count) refuse_values(r, v, conv);
  for (double x : v) {
    if (!(std::abs(x) <= std::numeric_limits<double>::max())) refuse_values(r, v, conv);
  }
}

}  // namespace

std::span<const RepInfo> reps() {
  return kReps;
}

std::span<const RepInfo> readable_reps() {
  return std::span<const RepInfo>(kReps.data(), kReadable);
}

const RepInfo& info(Rep rep) {
  const auto k = static_cast<std::size_t>(rep);
  if (k >= kRepCount) [[unlikely]] throw std::out_of_range("orient::info: not a representation");
  return kReps[k];
}

std::optional<Rep> parse_rep(std::string_view name) {
  for (const RepInfo& r : kReps) {
    if (r.name == name) return r.rep;
  }
  return std::nullopt;
}

std::string_view rep_name(Rep rep) {
  return info(rep).name;
}

std::span<const std::size_t> value_counts(Rep rep) {
  return info(rep).counts;
}

bool takes_count(Rep rep, std::size_t n) {
  const std::span<const std::size_t> c = value_counts(rep);
  return std::find(c.begin(), c.end(), n) != c.end();
}

std::span<const std::size_t> value_counts(Rep rep, const Convention& conv) {
  if (!conv.pose) return value_counts(rep);
  const PoseCounts& p = kPoseCounts[static_cast<std::size_t>(info(rep).rep)];
  return std::span<const std::size_t>(p.n.data(), p.size);
}

bool takes_count(Rep rep, std::size_t n, const Convention& conv) {
  const std::span<const std::size_t> c = value_counts(rep, conv);
  return std::find(c.begin(), c.end(), n) != c.end();
}

std::size_t output_count(Rep rep, const Convention& conv) {
  const std::span<const std::size_t> counts = value_counts(rep, conv);
  return conv.homogeneous ? counts.back() : counts.front();
}

double half_turn(AngleUnit unit) {
  return unit == AngleUnit::degrees ? 180.0 : kPi;
}

std::vector<Scale> value_scales(Rep rep, const Convention& conv, Scale translation) {
  std::vector<Scale> s;
  const Convention rotation = without_pose(conv);
  if (conv.pose && info(rep).matrix) {  // [R|t]: the translation is a column (row) of it
    const std::size_t count = output_count(rep, conv);
    s.assign(count, Scale{Scale::Kind::fixed, 1.0});
    for (int i = 0; i < 3; ++i) s[pose_index(i, 3, count, conv)] = translation;
    return s;
  }
  if (conv.pose) s.assign(3, translation);
  info(rep).scales(rotation, s);
  return s;
}

Mat3 matrix_from_values(std::span<const double> v, const Convention& conv) {
  const int n = v.size() == 16 ? 4 : 3;
  Mat3 m;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const std::size_t at = matrix_index(r, c, n, conv);
      if (r < 3 && c < 3) {
        element(m, r, c) = v[at];
        continue;
      }
      // Precondition of a 4x4: a pure rotation, last row and column 0 0 0 1.
      const double expected = (r == 3 && c == 3) ? 1.0 : 0.0;
      if (std::abs(v[at] - expected) > kRoundingTolerance) {
        const bool translation = c == 3 && r < 3;  // (r, c) of the matrix for column vectors
        // (named as written: for row vectors, the entry of the transpose)
        throw InvalidValue("4x4 matrix is not a pure rotation: " + pose_entry_name(r, c, conv) +
                               " is " + number_text(v[at]) +
                               ", expected " + number_text(expected) +
                               (translation ? " (a translation: --pose reads rotations with translations)" : ""),
                           static_cast<int>(at));
      }
    }
  }
  return m;
}

std::string describe_values(Rep rep, const Convention& conv) {
  if (conv.pose && rep != Rep::all) {
    if (info(rep).matrix) {
      return conv.row_vectors ? "12 (4x3 [R; t]) or 16 pose matrix entries"
                              : "12 (3x4 [R|t]) or 16 pose matrix entries";
    }
    return "tx ty tz, then " + info(rep).describe(without_pose(conv));
  }
  return info(rep).describe(conv);
}

std::vector<std::string> field_names(Rep rep, const Convention& conv, std::size_t count) {
  const RepInfo& r = info(rep);
  if (!conv.pose) return r.names(conv, count);
  const Convention rotation = without_pose(conv);
  if (!r.matrix) {  // tx ty tz, then the rotation's
    std::vector<std::string> names = {"tx", "ty", "tz"};
    for (std::string& n : r.names(rotation, count - 3)) names.push_back(std::move(n));
    return names;
  }
  std::vector<std::string> names(count);
  for (int i = 0; i < (count == 16 ? 4 : 3); ++i) {
    for (int c = 0; c < 4; ++c) names[pose_index(i, c, count, conv)] = pose_entry_name(i, c, conv);
  }
  return names;
}

std::vector<std::vector<std::string>> field_families(Rep rep, const Convention& conv) {
  return info(rep).families(without_pose(conv));
}

std::vector<std::vector<std::string>> position_families() {
  return {{"tx", "ty", "tz"}, {"px", "py", "pz"}, {"x", "y", "z"}};
}

EulerSlot euler_slot(const Convention& c, std::size_t n) {
  const int axis = c.order.axes[n];
  std::size_t at = n;
  if (c.xyz_angles) {
    for (std::size_t k = 0; k < 3; ++k) {
      if (c.listed_axes[k] == axis) at = k;
    }
  }
  return {at, (c.negated_axes >> axis & 1U) != 0 ? -1.0 : 1.0};
}

std::string euler_listing_words(const Convention& c) {
  std::string s;
  if (c.xyz_angles) {
    s = "listed";
    for (std::size_t k = 0; k < 3; ++k) (s += ' ') += kAxisLetter[c.listed_axes[k]];
  }
  if (c.negated_axes != 0) {
    if (!s.empty()) s += ", ";
    s += negated_words(c) + " negated";
  }
  return s;
}

std::vector<double> canonical_values(Rep rep, std::span<const double> v, const Convention& conv) {
  const RepInfo& r = info(rep);
  if (r.unlist == nullptr) throw InvalidValue("'all' is written, not read: give the representation of the input");
  check_values(r, v, conv);
  std::vector<double> c(r.canonical_count);
  r.unlist(v, conv, c.data());
  return c;
}

namespace {

// decode() and encode() of values listed otherwise than the representation's own order, or
// in a --frame; encode() of Rep::all. (Out of line: the common record's call then saves
// fewer registers and keeps a small frame.)
[[gnu::noinline]] UnitQuat decode_other(const RepInfo& r, std::span<const double> v, const Convention& conv,
                                    Notes& notes) {
  double c[kMaxListed];
  const bool own = v.size() == r.canonical_count && r.as_own(conv);  // (a 4x4 is listed otherwise)
  if (!own) r.unlist(v, conv, c);
  const UnitQuat q = r.decode(own ? v.data() : c, conv, notes);
  return conv.frame ? to_reference(*conv.frame, q) : q;
}
[[gnu::noinline]] void encode_listed(const RepInfo& r, const UnitQuat& q, const Convention& conv, double* out,
                                     Notes& notes) {
  double c[kMaxListed];
  r.encode(q, conv, c, notes);
  r.list(c, conv, out);
}
// encode() of one representation, q in the output's frame (conv's frame is not looked at).
inline void encode_one(Rep rep, const UnitQuat& q, const Convention& conv, std::vector<double>& out, Notes& notes) {
  const RepInfo& r = info(rep);
  const std::size_t n = output_count(rep, conv);
  double c[kMaxListed];
  if (r.as_own(conv)) {  // listed as they are: the common record
    r.encode(q, conv, c, notes);
  } else {
    encode_listed(r, q, conv, c, notes);
  }
  for (std::size_t k = 0; k < n; ++k) out.push_back(c[k]);
}
[[gnu::noinline]] void encode_other(Rep rep, const UnitQuat& in_reference, const Convention& conv,
                                    std::vector<double>& out, Notes& notes) {
  const UnitQuat q = conv.frame ? from_reference(*conv.frame, in_reference) : in_reference;
  if (rep != Rep::all) {
    encode_one(rep, q, conv, out, notes);
    return;
  }
  for (Rep part : kAllParts) encode_one(part, q, conv, out, notes);
}

}  // namespace

UnitQuat decode(Rep rep, std::span<const double> v, const Convention& conv, Notes& notes) {
  const RepInfo& r = info(rep);
  if (r.decode == nullptr) throw InvalidValue("'all' is written, not read: give the representation of the input");
  check_values(r, v, conv);
  if (conv.frame || v.size() != r.canonical_count || !r.as_own(conv)) return decode_other(r, v, conv, notes);
  return r.decode(v.data(), conv, notes);  // the common record: values in the own order
}

void encode(Rep rep, const UnitQuat& q, const Convention& conv, std::vector<double>& out, Notes& notes) {
  if (conv.frame || rep == Rep::all) {
    encode_other(rep, q, conv, out, notes);
    return;
  }
  encode_one(rep, q, conv, out, notes);
}

namespace {

// decode() of `values`, its errors' value indices moved by `index` (a value's place in
// the record from its place in `values`).
template <class Index>
UnitQuat decode_part(Rep rep, std::span<const double> values, const Convention& conv, Notes& notes, Index index) {
  try {
    return decode(rep, values, conv, notes);
  } catch (const InvalidValue& e) {
    // (the one rule of core/errors.hpp, through the layout's index: a message naming no
    // value points at the rotation's first)
    throw InvalidValue(e.what(), static_cast<int>(index(static_cast<std::size_t>(std::max(e.value_index(), 0)))));
  }
}

}  // namespace

Pose decode_pose(Rep rep, std::span<const double> v, const Convention& conv, Notes& notes) {
  if (!conv.pose) return Pose{decode(rep, v, conv, notes)};  // a rotation: t = 0
  if (!takes_count(rep, v.size(), conv)) {
    throw InvalidValue("expected " + describe_values(rep, conv) + " for a pose, found " + std::to_string(v.size()));
  }
  for (std::size_t n = 0; n < v.size(); ++n) {
    if (!std::isfinite(v[n])) throw InvalidValue("not a finite number: " + number_text(v[n]), static_cast<int>(n));
  }
  Convention rotation = without_pose(conv);
  Pose p;
  if (!info(rep).matrix) {
    p.t = Vec3(v[0], v[1], v[2]);
    p.q = decode_part(rep, v.subspan(3), rotation, notes, [](std::size_t k) { return k + 3; });
  } else {
    const std::size_t count = v.size();
    if (count == 16) {  // precondition: the last row of H is 0 0 0 1
      for (int c = 0; c < 4; ++c) {
        const std::size_t at = pose_index(3, c, count, conv);
        const double expected = c == 3 ? 1.0 : 0.0;
        if (std::abs(v[at] - expected) > kRoundingTolerance) {
          throw InvalidValue(std::string("4x4 pose: the last ") + (conv.row_vectors ? "column" : "row") +
                                 " must be 0 0 0 1, but " + pose_entry_name(3, c, conv) + " is " +
                                 number_text(v[at]),
                             static_cast<int>(at));
        }
      }
    }
    std::array<double, 9> r{};  // R row by row, for column vectors
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) r[static_cast<std::size_t>(i * 3 + j)] = v[pose_index(i, j, count, conv)];
    }
    // A uniform scale s keeps the columns orthogonal with length s: name it, as a
    // rotation's check would only say "far from orthogonal".
    const double s0 = libm::hypot(r[0], r[3], r[6]), s1 = libm::hypot(r[1], r[4], r[7]),
                 s2 = libm::hypot(r[2], r[5], r[8]);
    const double smax = std::max({s0, s1, s2}), smin = std::min({s0, s1, s2});
    if (smax - smin <= kOrthogonalityLimit * smax && std::abs(smax - 1) > kOrthogonalityLimit) {
      throw InvalidValue("the 3x3 part of the pose has a uniform scale of " + number_text(smax) +
                         ": a pose is a rotation and a translation (divide the scale out)");
    }
    rotation.row_vectors = rotation.column_major = rotation.homogeneous = false;
    p.q = decode_part(rep, r, rotation, notes, [&](std::size_t k) {
      return pose_index(static_cast<int>(k / 3), static_cast<int>(k % 3), count, conv);
    });
    p.t = pose_translation_values(rep, v, conv);
  }
  if (conv.frame) p.t = conv.frame->to_reference * p.t;
  return p;
}

std::vector<double> pose_rotation_values(Rep rep, std::span<const double> v, const Convention& conv) {
  if (!info(rep).matrix) return {v.begin() + 3, v.end()};
  std::vector<double> r(9);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[matrix_index(i, j, 3, conv)] = v[pose_index(i, j, v.size(), conv)];
  }
  return r;
}

Vec3 pose_translation_values(Rep rep, std::span<const double> v, const Convention& conv) {
  if (!info(rep).matrix) return Vec3(v[0], v[1], v[2]);
  const std::size_t count = v.size();
  return Vec3(v[pose_index(0, 3, count, conv)], v[pose_index(1, 3, count, conv)], v[pose_index(2, 3, count, conv)]);
}

void encode_pose(Rep rep, const Pose& p, const Convention& conv, std::vector<double>& out, Notes& notes) {
  if (!conv.pose) {  // the rotation alone
    encode(rep, p.q, conv, out, notes);
    return;
  }
  Convention rotation = without_pose(conv);
  const Vec3 t = conv.frame ? glm::transpose(conv.frame->to_reference) * p.t : p.t;
  if (!info(rep).matrix) {
    out.insert(out.end(), {t.x, t.y, t.z});
    encode(rep, p.q, rotation, out, notes);
    return;
  }
  rotation.row_vectors = rotation.column_major = rotation.homogeneous = false;
  std::vector<double> r;  // R row by row, for column vectors
  r.reserve(9);
  encode(rep, p.q, rotation, r, notes);
  const std::size_t count = output_count(rep, conv);
  const std::size_t base = out.size();
  out.resize(base + count, 0.0);
  for (int i = 0; i < (count == 16 ? 4 : 3); ++i) {
    for (int j = 0; j < 4; ++j) {
      const double value = i == 3 ? (j == 3 ? 1.0 : 0.0) : j == 3 ? t[i] : r[static_cast<std::size_t>(i * 3 + j)];
      out[base + pose_index(i, j, count, conv)] = value;
    }
  }
}

}  // namespace orient
