#include "core/representation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/axis_angle.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/matrix.hpp"
#include "core/quaternion.hpp"

namespace orient {

namespace {

constexpr std::array<std::string_view, 6> kRepNames = {"euler", "quat", "mat", "axis", "rotvec", "all"};

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

double from_radians(double a, AngleUnit unit) {
  return unit == AngleUnit::degrees ? a * (180 / kPi) : a;
}

// Position of matrix entry (row, col) in the list of n x n values.
std::size_t matrix_index(int row, int col, int n, const Convention& conv) {
  // --row-vectors lists the transpose; --column-major lists columns first. Both at once
  // cancel out, which is why OpenGL's column-major memory of a column-vector matrix reads
  // as the row-major text of the row-vector matrix.
  const bool by_columns = conv.column_major != conv.row_vectors;
  return static_cast<std::size_t>(by_columns ? col * n + row : row * n + col);
}

Quat matrix_to_unit_quat(const Mat3& raw, Notes& notes) {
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

}  // namespace

std::optional<Rep> parse_rep(std::string_view name) {
  for (std::size_t n = 0; n < kRepNames.size(); ++n) {
    if (kRepNames[n] == name) return static_cast<Rep>(n);
  }
  return std::nullopt;
}

std::string_view rep_name(Rep rep) {
  return kRepNames[static_cast<std::size_t>(rep)];
}

std::span<const std::size_t> value_counts(Rep rep) {
  static constexpr std::size_t three[] = {3};
  static constexpr std::size_t four[] = {4};
  static constexpr std::size_t mat[] = {9, 16};
  static constexpr std::size_t all[] = {23, 30};
  switch (rep) {
    case Rep::quat:
    case Rep::axis: return four;
    case Rep::mat: return mat;
    case Rep::all: return all;
    case Rep::euler:
    case Rep::rotvec: break;
  }
  return three;
}

std::span<const std::size_t> value_counts(Rep rep, const Convention& conv) {
  if (!conv.pose) return value_counts(rep);
  static constexpr std::size_t six[] = {6};
  static constexpr std::size_t seven[] = {7};
  static constexpr std::size_t mat[] = {12, 16};
  switch (rep) {
    case Rep::quat:
    case Rep::axis: return seven;
    case Rep::mat: return mat;
    case Rep::all: {  // the translation, then every representation of the rotation
      static constexpr std::size_t all[] = {26, 33};
      return all;
    }
    case Rep::euler:
    case Rep::rotvec: break;
  }
  return six;
}

bool takes_count(Rep rep, std::size_t n, const Convention& conv) {
  for (std::size_t c : value_counts(rep, conv)) {
    if (c == n) return true;
  }
  return false;
}

std::size_t output_count(Rep rep, const Convention& conv) {
  const std::span<const std::size_t> counts = value_counts(rep, conv);
  return conv.homogeneous ? counts.back() : counts.front();
}

namespace {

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

std::vector<std::string> pose_field_names(Rep rep, const Convention& conv, std::size_t count) {
  Convention rotation = conv;
  rotation.pose = false;
  if (rep != Rep::mat) {
    std::vector<std::string> names = {"tx", "ty", "tz"};
    for (std::string& n : field_names(rep, rotation, count - 3)) names.push_back(std::move(n));
    return names;
  }
  std::vector<std::string> names(count);
  for (int r = 0; r < (count == 16 ? 4 : 3); ++r) {
    for (int c = 0; c < 4; ++c) names[pose_index(r, c, count, conv)] = pose_entry_name(r, c, conv);
  }
  return names;
}

}  // namespace

double half_turn(AngleUnit unit) {
  return unit == AngleUnit::degrees ? 180.0 : kPi;
}

std::vector<Scale> value_scales(Rep rep, const Convention& conv, Scale translation) {
  const Scale unit{Scale::Kind::fixed, 1.0};
  const Scale angle{Scale::Kind::fixed, half_turn(conv.unit)};
  std::vector<Scale> s;
  Convention rotation = conv;
  rotation.pose = false;
  if (conv.pose && rep == Rep::mat) {  // [R|t]: the translation is a column (row) of it
    const std::size_t count = output_count(Rep::mat, conv);
    s.assign(count, unit);
    for (int i = 0; i < 3; ++i) s[pose_index(i, 3, count, conv)] = translation;
    return s;
  }
  if (conv.pose) s.assign(3, translation);
  switch (rep) {
    case Rep::euler: s.insert(s.end(), 3, Scale{Scale::Kind::fixed, angle.size, true}); break;
    case Rep::quat: s.insert(s.end(), 4, unit); break;
    case Rep::mat: s.insert(s.end(), output_count(Rep::mat, rotation), unit); break;
    case Rep::axis: s.insert(s.end(), {unit, unit, unit, angle}); break;
    case Rep::rotvec: s.insert(s.end(), 3, Scale{Scale::Kind::fixed, kPi}); break;  // radians always
    case Rep::all:
      for (Rep part : kAllParts) {
        const std::vector<Scale> p = value_scales(part, rotation);
        s.insert(s.end(), p.begin(), p.end());
      }
      break;
  }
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

bool takes_count(Rep rep, std::size_t n) {
  for (std::size_t c : value_counts(rep)) {
    if (c == n) return true;
  }
  return false;
}

std::string describe_values(Rep rep, const Convention& conv) {
  if (conv.pose && rep != Rep::all) {
    if (rep == Rep::mat) return conv.row_vectors ? "12 (4x3 [R; t]) or 16 pose matrix entries"
                                                 : "12 (3x4 [R|t]) or 16 pose matrix entries";
    Convention rotation = conv;
    rotation.pose = false;
    return "tx ty tz, then " + describe_values(rep, rotation);
  }
  const char* unit = conv.unit == AngleUnit::degrees ? "degrees" : "radians";
  switch (rep) {
    case Rep::euler:
      return "3 angles in " + std::string(unit) + " (" + conv.order.name() +
             (conv.xyz_angles ? ", listed x y z)" : ")");
    case Rep::quat: return conv.scalar_last ? "4 values (x y z w)" : "4 values (w x y z)";
    case Rep::mat: return "9 or 16 matrix entries";
    case Rep::axis: return "4 values (ax ay az angle in " + std::string(unit) + ")";
    case Rep::rotvec: return "3 values (rx ry rz, radians)";
    case Rep::all: return "every representation";
  }
  return {};
}

std::vector<std::string> field_names(Rep rep, const Convention& conv, std::size_t count) {
  if (conv.pose && rep != Rep::all) return pose_field_names(rep, conv, count);
  switch (rep) {
    case Rep::euler: {
      if (conv.rpy_names && !conv.order.proper()) {
        static const char* const kByAxis[3] = {"roll", "pitch", "yaw"};
        std::vector<std::string> names;
        for (std::size_t n = 0; n < 3; ++n) {  // the angle listed n-th is about this axis
          names.emplace_back(kByAxis[conv.xyz_angles ? n : static_cast<std::size_t>(conv.order.axes[n])]);
        }
        return names;
      }
      return conv.xyz_angles ? std::vector<std::string>{"x", "y", "z"}
                             : std::vector<std::string>{"alpha", "beta", "gamma"};
    }
    case Rep::quat: return conv.scalar_last ? std::vector<std::string>{"x", "y", "z", "w"}
                                            : std::vector<std::string>{"w", "x", "y", "z"};
    case Rep::mat: {
      const int n = count == 16 ? 4 : 3;
      std::vector<std::string> names;
      for (int a = 1; a <= n; ++a) {
        for (int b = 1; b <= n; ++b) {
          const int row = conv.column_major ? b : a, col = conv.column_major ? a : b;
          // (Built by append: GCC 12 at -O3 warns falsely, -Wrestrict, on "m" + string.)
          std::string name = "m";
          name.append(std::to_string(row)).append(std::to_string(col));
          names.push_back(std::move(name));
        }
      }
      return names;
    }
    case Rep::axis: return {"ax", "ay", "az", "angle"};
    case Rep::rotvec: return {"rx", "ry", "rz"};
    case Rep::all: {  // each part's names; Euler's x y z renamed apart from the quaternion's
      std::vector<std::string> names;
      Convention rotation = conv;  // a pose's translation first, then the rotation's parts
      rotation.pose = false;
      if (conv.pose) {
        names = {"tx", "ty", "tz"};
        count -= 3;
      }
      for (Rep part : kAllParts) {
        const std::size_t n = part == Rep::mat ? (count == 30 ? 16 : 9) : value_counts(part)[0];
        for (std::string name : field_names(part, rotation, n)) {
          names.push_back(part == Rep::euler && conv.xyz_angles ? "euler_" + name : name);
        }
      }
      return names;
    }
  }
  return {};
}

std::vector<std::vector<std::string>> field_aliases(Rep rep, const Convention& conv) {
  if (conv.pose) {  // tx ty tz have none; the rotation's follow them
    Convention rotation = conv;
    rotation.pose = false;
    std::vector<std::vector<std::string>> a = field_aliases(rep, rotation);
    if (!a.empty()) a.insert(a.begin(), 3, {});
    return a;
  }
  switch (rep) {
    case Rep::quat: {
      std::vector<std::vector<std::string>> a;
      for (const std::string& n : field_names(rep, conv, 4)) a.push_back({"q" + n});
      return a;
    }
    case Rep::euler: {
      if (conv.order.proper()) return {};
      static const char* const kAngle[3][2] = {{"roll", "rx"}, {"pitch", "ry"}, {"yaw", "rz"}};
      std::vector<std::vector<std::string>> a;
      for (std::size_t n = 0; n < 3; ++n) {  // the angle listed n-th is about this axis
        const auto k = conv.xyz_angles ? n : static_cast<std::size_t>(conv.order.axes[n]);
        a.push_back({kAngle[k][0], kAngle[k][1]});
      }
      return a;
    }
    case Rep::rotvec: return {{"rvx"}, {"rvy"}, {"rvz"}};
    case Rep::mat:
    case Rep::axis:
    case Rep::all: break;
  }
  return {};
}

namespace {

// (Inline in decode(), so that the common case costs one test of conv.frame.)
[[gnu::always_inline]] inline Quat decode_in_frame(Rep rep, std::span<const double> v, const Convention& conv, Notes& notes) {
  if (!takes_count(rep, v.size())) {
    throw InvalidValue("expected " + describe_values(rep, conv) + " for " +
                       std::string(rep_name(rep)) + ", found " + std::to_string(v.size()));
  }
  for (std::size_t n = 0; n < v.size(); ++n) {
    if (!std::isfinite(v[n])) {
      throw InvalidValue("not a finite number: " + number_text(v[n]), static_cast<int>(n));
    }
  }
  switch (rep) {
    case Rep::euler: {
      if (!conv.xyz_angles) return euler_to_quat(conv.order, Vec3(v[0], v[1], v[2]), conv.unit);
      // Listed x y z: the sequence's n-th angle is the one about its n-th axis.
      const auto& a = conv.order.axes;
      return euler_to_quat(conv.order, Vec3(v[static_cast<std::size_t>(a[0])], v[static_cast<std::size_t>(a[1])],
                                            v[static_cast<std::size_t>(a[2])]),
                           conv.unit);
    }
    case Rep::quat: {
      const Quat q = conv.scalar_last ? Quat(v[3], v[0], v[1], v[2]) : Quat(v[0], v[1], v[2], v[3]);
      notes.quat_norm = norm(q);
      return normalize(q);
    }
    case Rep::mat: return matrix_to_unit_quat(matrix_from_values(v, conv), notes);
    case Rep::axis: return axis_angle_to_quat(Vec3(v[0], v[1], v[2]), v[3], conv.unit);
    case Rep::rotvec: return rotvec_to_quat(Vec3(v[0], v[1], v[2]));
    case Rep::all: break;
  }
  throw InvalidValue("'all' is written, not read: give the representation of the input");
}

}  // namespace

Quat decode(Rep rep, std::span<const double> v, const Convention& conv, Notes& notes) {
  const Quat q = decode_in_frame(rep, v, conv, notes);
  return conv.frame ? to_reference(*conv.frame, q) : q;
}

void encode(Rep rep, const Quat& in_reference, const Convention& conv, std::vector<double>& out,
            Notes& notes) {
  const Quat q = conv.frame ? from_reference(*conv.frame, in_reference) : in_reference;
  switch (rep) {
    case Rep::euler: {
      const EulerAngles e = quat_to_euler(conv.order, q);
      notes.gimbal_lock = notes.gimbal_lock || e.gimbal_lock;
      const std::size_t base = out.size();
      out.resize(base + 3);
      for (int n = 0; n < 3; ++n) {
        const std::size_t at = conv.xyz_angles ? static_cast<std::size_t>(conv.order.axes[static_cast<std::size_t>(n)])
                                               : static_cast<std::size_t>(n);
        out[base + at] = from_radians(e.angles[n], conv.unit);
      }
      return;
    }
    case Rep::quat: {
      const Quat c = conv.canonical ? canonical(q) : q;
      if (conv.scalar_last) {
        out.insert(out.end(), {c.x, c.y, c.z, c.w});
      } else {
        out.insert(out.end(), {c.w, c.x, c.y, c.z});
      }
      return;
    }
    case Rep::mat: {
      const Mat3 m = quat_to_mat(q);
      const int n = conv.homogeneous ? 4 : 3;
      const std::size_t base = out.size();
      out.resize(base + static_cast<std::size_t>(n * n), 0.0);
      for (int r = 0; r < n; ++r) {
        for (int c = 0; c < n; ++c) {
          const double value = (r < 3 && c < 3) ? element(m, r, c) : (r == c ? 1.0 : 0.0);
          out[base + matrix_index(r, c, n, conv)] = value;
        }
      }
      return;
    }
    case Rep::axis: {
      const AxisAngle a = quat_to_axis_angle(q);
      out.insert(out.end(), {a.axis.x, a.axis.y, a.axis.z, from_radians(a.angle, conv.unit)});
      return;
    }
    case Rep::rotvec: {
      const Vec3 r = quat_to_rotvec(q);
      out.insert(out.end(), {r.x, r.y, r.z});
      return;
    }
    case Rep::all: {
      Convention in_frame = conv;  // q is in the output's frame already
      in_frame.frame.reset();
      for (Rep part : kAllParts) encode(part, q, in_frame, out, notes);
      return;
    }
  }
}

namespace {

// decode() of `values`, its errors' value indices moved by `index` (a value's place in
// the record from its place in `values`).
template <class Index>
Quat decode_part(Rep rep, std::span<const double> values, const Convention& conv, Notes& notes, Index index) {
  try {
    return decode(rep, values, conv, notes);
  } catch (const InvalidValue& e) {
    if (e.value_index() < 0) throw;
    throw InvalidValue(e.what(), static_cast<int>(index(static_cast<std::size_t>(e.value_index()))));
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
  Convention rotation = conv;
  rotation.pose = false;
  Pose p;
  if (rep != Rep::mat) {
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
    const double s0 = std::hypot(r[0], r[3], r[6]), s1 = std::hypot(r[1], r[4], r[7]),
                 s2 = std::hypot(r[2], r[5], r[8]);
    const double smax = std::max({s0, s1, s2}), smin = std::min({s0, s1, s2});
    if (smax - smin <= kOrthogonalityLimit * smax && std::abs(smax - 1) > kOrthogonalityLimit) {
      throw InvalidValue("the 3x3 part of the pose has a uniform scale of " + number_text(smax) +
                         ": a pose is a rotation and a translation (divide the scale out)");
    }
    rotation.row_vectors = rotation.column_major = rotation.homogeneous = false;
    p.q = decode_part(Rep::mat, r, rotation, notes, [&](std::size_t k) {
      return pose_index(static_cast<int>(k / 3), static_cast<int>(k % 3), count, conv);
    });
    p.t = Vec3(v[pose_index(0, 3, count, conv)], v[pose_index(1, 3, count, conv)], v[pose_index(2, 3, count, conv)]);
  }
  if (conv.frame) p.t = conv.frame->to_reference * p.t;
  return p;
}

std::vector<double> pose_rotation_values(Rep rep, std::span<const double> v, const Convention& conv) {
  if (rep != Rep::mat) return {v.begin() + 3, v.end()};
  std::vector<double> r(9);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[matrix_index(i, j, 3, conv)] = v[pose_index(i, j, v.size(), conv)];
  }
  return r;
}

void encode_pose(Rep rep, const Pose& p, const Convention& conv, std::vector<double>& out, Notes& notes) {
  if (!conv.pose) {  // the rotation alone
    encode(rep, p.q, conv, out, notes);
    return;
  }
  Convention rotation = conv;
  rotation.pose = false;
  const Vec3 t = conv.frame ? glm::transpose(conv.frame->to_reference) * p.t : p.t;
  if (rep != Rep::mat) {
    out.insert(out.end(), {t.x, t.y, t.z});
    encode(rep, p.q, rotation, out, notes);
    return;
  }
  rotation.row_vectors = rotation.column_major = rotation.homogeneous = false;
  std::vector<double> r;  // R row by row, for column vectors
  r.reserve(9);
  encode(Rep::mat, p.q, rotation, r, notes);
  const std::size_t count = output_count(Rep::mat, conv);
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
