// explain: the worked steps of a command (cli/explain.hpp), in the lecture's notation with
// the numbers substituted. Each step is a step of the command's own path: the values as
// listed under its conventions turned into the representation's own order, the
// conversion (the lecture's formulas, evaluated, and the core's result), the frames, the
// output's listing; the command then writes its output as always.
#include "cli/explain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "core/axis_angle.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/interpolate.hpp"
#include "core/libm.hpp"
#include "core/matrix.hpp"
#include "core/quaternion.hpp"
#include "io/number.hpp"

namespace orient::cli {

namespace {

// A number for reading: at most 6 decimals, trailing zeros dropped, never -0.
std::string n(double v) {
  std::string s;
  io::append_number(s, std::abs(v) < 5e-7 ? 0.0 : v, 6);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}
// An operand after an operator: negatives in parentheses, "0.5 - (-0.146447)".
std::string p(double v) {
  const std::string s = n(v);
  return s.starts_with('-') ? "(" + s + ")" : s;
}
std::string q4(const Quat& q) {
  return "(" + n(q.w) + ", " + n(q.x) + ", " + n(q.y) + ", " + n(q.z) + ")";
}
std::string v3(const Vec3& v) {
  return "(" + n(v.x) + ", " + n(v.y) + ", " + n(v.z) + ")";
}
std::string list(std::span<const double> v) {
  std::string s;
  for (double x : v) {  // (appended: GCC 12 warns falsely, -Wrestrict, on " " + string)
    if (!s.empty()) s += ' ';
    s += n(x);
  }
  return s;
}
const char* kAxis[3] = {"x", "y", "z"};

// The convention of a representation's own values (RepInfo): the sequence and the unit of
// `c`, nothing listed otherwise, no frame, no pose.
Convention own(const Convention& c) {
  Convention k;
  k.order = c.order;
  k.unit = c.unit;
  return k;
}

class Explainer {
 public:
  explicit Explainer(const Convention& conv) : c_(own(conv)) {}
  std::string text;

  void line(const std::string& s) { text += s + "\n"; }

  std::string deg(double radians) const {
    return c_.unit == AngleUnit::degrees ? n(radians * 180 / kPi) + " degrees"
                                         : n(radians) + " rad";
  }

  // euler -> matrix the lecture's way: the turn about each axis written out, then their
  // product in the sequence's order.
  void euler_matrix(std::span<const double> v) {
    const EulerOrder& o = c_.order;
    using M3 = std::array<std::array<double, 3>, 3>;
    auto factor = [&](int axis, double angle) {
      const SinCos t = sincos(angle, c_.unit);
      const double c = t.cos, s = t.sin;
      const M3 m = axis == 0   ? M3{{{1, 0, 0}, {0, c, -s}, {0, s, c}}}
                   : axis == 1 ? M3{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}}
                               : M3{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
      line("  R" + std::string(kAxis[axis]) + "(" + n(angle) + "): cos = " + n(c) + ", sin = " + n(s));
      rows(m);
      return m;
    };
    auto mul = [](const M3& a, const M3& b) {
      M3 r{};
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j)
          for (std::size_t k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
      return r;
    };
    // The factors left to right: extrinsic R = R3 R2 R1 (the first turn rightmost, about
    // the fixed axes); intrinsic R = R1 R2 R3 (each turn about the axes the previous moved).
    std::array<std::size_t, 3> at = o.intrinsic ? std::array<std::size_t, 3>{0, 1, 2} : std::array<std::size_t, 3>{2, 1, 0};
    std::string product = "R =";
    for (std::size_t k : at) product += " R" + std::string(kAxis[o.axes[k]]) + "(" + n(v[k]) + ")";
    line("Euler angles, --order " + o.name() + ": " + product +
         (o.intrinsic ? " (intrinsic: about the moving axes, the first turn leftmost)"
                      : " (extrinsic: about the fixed axes, the first turn rightmost)"));
    line("each factor is the turn about its axis:");
    std::array<M3, 3> f;
    for (std::size_t k : at) f[k] = factor(o.axes[k], v[k]);
    const M3 right = mul(f[at[1]], f[at[2]]);
    line("R" + std::string(kAxis[o.axes[at[1]]]) + " R" + kAxis[o.axes[at[2]]] + " =");
    rows(right);
    line("R = R" + std::string(kAxis[o.axes[at[0]]]) + " (R" + kAxis[o.axes[at[1]]] + " R" + kAxis[o.axes[at[2]]] + ") =");
    rows(mul(f[at[0]], right));
  }

  // The textbook extraction of Tait-Bryan angles from matrix entries: for the extrinsic
  // axes i j k (R = Rk(c) Rj(b) Ri(a)) and e the sign of that permutation,
  // b = asin(-e r_ki), a = atan2(e r_kj, r_kk), c = atan2(e r_ji, r_ii).
  void extraction(const Mat3& m) {
    const EulerOrder& o = c_.order;
    const std::array<int, 3> ext = o.intrinsic ? std::array<int, 3>{o.axes[2], o.axes[1], o.axes[0]} : o.axes;
    const int i = ext[0], j = ext[1], k = ext[2];
    const double e = ((j - i + 3) % 3 == 1) ? 1 : -1;
    auto r = [&](int row, int col) { return element(m, row, col); };
    auto name = [](int row, int col) { return "r" + std::to_string(row + 1) + std::to_string(col + 1); };
    const std::string es = e > 0 ? "" : "-";
    line("the textbook extraction from the matrix entries, R = R" + std::string(kAxis[k]) + "(c) R" + kAxis[j] +
         "(b) R" + kAxis[i] + "(a)" + (o.intrinsic ? " (intrinsic " + o.name() + " written in reverse)" : "") + ":");
    const double sb = -e * r(k, i);
    line("  b = asin(" + std::string(e > 0 ? "-" : "") + name(k, i) + ") = asin(" + n(sb) + ") = " +
         deg(libm::asin(std::clamp(sb, -1.0, 1.0))));
    // Gimbal lock where the command's own route finds it (core/euler: kGimbalLockTolerance
    // on b), so that the words say what the output does.
    Notes route;
    std::vector<double> written;
    encode(Rep::euler, normalize(mat_to_quat(m)), c_, written, route);
    if (route.gimbal_lock) {
      line("  cos b = 0: gimbal lock; a and c are not determined apart (only their " +
           std::string(sb > 0 ? "difference" : "sum") + "): the quaternion route below sets the third to 0");
      return;
    }
    line("  a = atan2(" + es + name(k, j) + ", " + name(k, k) + ") = atan2(" + n(e * r(k, j)) + ", " + n(r(k, k)) +
         ") = " + deg(libm::atan2(e * r(k, j), r(k, k))));
    line("  c = atan2(" + es + name(j, i) + ", " + name(i, i) + ") = atan2(" + n(e * r(j, i)) + ", " + n(r(i, i)) +
         ") = " + deg(libm::atan2(e * r(j, i), r(i, i))));
  }

  // euler -> quaternion, the product of the factor quaternions.
  UnitQuat euler(std::span<const double> v) {
    const EulerOrder& o = c_.order;
    const double k = c_.unit == AngleUnit::degrees ? kPi / 180 : 1;
    std::string r = "R = ";
    for (int i = 0; i < 3; ++i) {
      const int at = o.intrinsic ? i : 2 - i;
      r += std::string(i ? " " : "") + "R" + kAxis[o.axes[static_cast<std::size_t>(at)]] + "(" +
           n(v[static_cast<std::size_t>(at)]) + ")";
    }
    line("Euler angles, --order " + o.name() + " (" +
         (o.intrinsic ? "intrinsic: about the moving axes" : "extrinsic: about the fixed axes") +
         "): " + r);
    line("each factor is q = (cos(theta/2), sin(theta/2) u) for its axis u:");
    UnitQuat f[3];
    for (std::size_t i = 0; i < 3; ++i) {
      const double half = v[i] * k / 2;
      const SinCos h = sincos(v[i] / 2, c_.unit);
      f[i] = axis_rotation(o.axes[i], v[i], c_.unit);
      line("  q" + std::string(kAxis[o.axes[i]]) + std::to_string(i + 1) + ": theta/2 = " +
           deg(half) + ", cos = " + n(h.cos) + ", sin = " + n(h.sin) + ", q = " + q4(f[i]));
    }
    // Extrinsic: q3 q2 q1 (the first rotation is rightmost); intrinsic: q1 q2 q3.
    const std::size_t a = o.intrinsic ? 0 : 2, b = 1, c = o.intrinsic ? 2 : 0;
    auto name = [&](std::size_t i) { return "q" + std::string(kAxis[o.axes[i]]) + std::to_string(i + 1); };
    line("q = " + name(a) + " " + name(b) + " " + name(c) +
         " (the rightmost is applied first; q1 q2 = (s1 s2 - u1.u2, s1 u2 + s2 u1 + u1 x u2))");
    const UnitQuat bc = product(f[b], f[c]);
    line("  " + name(b) + " " + name(c) + " = " + q4(bc));
    const UnitQuat q = euler_to_quat(o, Vec3(v[0], v[1], v[2]), c_.unit);
    line("  " + name(a) + " (" + name(b) + " " + name(c) + ") = " + q4(product(f[a], bc)));
    return q;
  }

  UnitQuat quat(std::span<const double> v) {
    const Quat raw = c_.scalar_last ? Quat(v[3], v[0], v[1], v[2]) : Quat(v[0], v[1], v[2], v[3]);
    const double len = norm(raw);
    line(std::string("quaternion q = (w, x, y, z) = ") + q4(raw));
    const UnitQuat q = normalize(raw);
    if (std::abs(len - 1) > kShownUnit) {
      line("|q| = sqrt(w^2 + x^2 + y^2 + z^2) = " + n(len) + ": a rotation needs |q| = 1, so q / |q| = " + q4(q));
    }
    return q;
  }

  UnitQuat axis(std::span<const double> v) {
    const Vec3 a(v[0], v[1], v[2]);
    const double len = glm::length(a);
    line("axis (" + n(v[0]) + ", " + n(v[1]) + ", " + n(v[2]) + "), angle theta = " + n(v[3]) +
         (c_.unit == AngleUnit::degrees ? " degrees" : " rad"));
    if (len == 0) {
      line("a zero axis with a zero angle is the identity");
    } else {
      const SinCos h = sincos(v[3] / 2, c_.unit);
      line("unit axis u = axis / |axis| = " + v3(a / len) + "; theta/2: cos = " + n(h.cos) +
           ", sin = " + n(h.sin));
      line("q = (cos(theta/2), sin(theta/2) u)");
    }
    return axis_angle_to_quat(a, v[3], c_.unit);
  }

  UnitQuat rotvec(std::span<const double> v) {
    const Vec3 r(v[0], v[1], v[2]);
    line("rotation vector r = " + v3(r) + ": angle theta = |r| = " + n(glm::length(r)) +
         " rad about u = r / |r|; q = (cos(theta/2), sin(theta/2) u)");
    return rotvec_to_quat(r);
  }

  UnitQuat mrp(std::span<const double> v) {
    const Vec3 p(v[0], v[1], v[2]);
    const double n2 = glm::dot(p, p);
    line("modified Rodrigues parameters p = " + v3(p) + " = u tan(theta/4): |p|^2 = " + n(n2) +
         (n2 > 1 ? ", more than 1: read as its shadow -p/|p|^2, the same rotation" : "") +
         "; q = (1 - |p|^2, 2p) / (1 + |p|^2)");
    return mrp_to_quat(p);
  }

  UnitQuat mat(std::span<const double> v) {
    Notes notes;
    const UnitQuat q = decode(Rep::mat, v, c_, notes);
    Mat3 m = quat_to_mat(q);  // the rotation used (after any projection)
    const Mat3 given = matrix_from_values(v, c_);
    line("matrix M (acting on column vectors, p' = M p):");
    for (int r = 0; r < 3; ++r) {
      line("  [" + n(element(given, r, 0)) + ", " + n(element(given, r, 1)) + ", " +
           n(element(given, r, 2)) + "]");
    }
    if (notes.orthogonality_error > kOrthogonalEpsilon) {
      char defect[32];
      std::snprintf(defect, sizeof defect, "%.2g", notes.orthogonality_error);
      line(std::string("M is not quite orthogonal (max |M^T M - I| = ") + defect +
           "): it is replaced by the nearest rotation");
      m = quat_to_mat(q);
    } else {
      m = given;
    }
    auto e = [&](int r, int c) { return element(m, r - 1, c - 1); };
    const double t4 = e(1, 1) + e(2, 2) + e(3, 3) + 1;
    line("trace of the 4x4 homogeneous M = m11 + m22 + m33 + 1 = 4w^2: " + n(e(1, 1)) + " + " +
         p(e(2, 2)) + " + " + p(e(3, 3)) + " + 1 = " + n(t4));
    const double x4 = 1 + e(1, 1) - e(2, 2) - e(3, 3), y4 = 1 - e(1, 1) + e(2, 2) - e(3, 3);
    const double z4 = 1 - e(1, 1) - e(2, 2) + e(3, 3);
    if (t4 >= x4 && t4 >= y4 && t4 >= z4) {
      const double w = std::sqrt(t4) / 2;
      line("w = sqrt(" + n(t4) + ")/2 = " + n(w) + ", and 4w = " + n(4 * w));
      line("x = (m32 - m23)/4w = (" + n(e(3, 2)) + " - " + p(e(2, 3)) + ")/" + n(4 * w) + " = " +
           n((e(3, 2) - e(2, 3)) / (4 * w)));
      line("y = (m13 - m31)/4w = (" + n(e(1, 3)) + " - " + p(e(3, 1)) + ")/" + n(4 * w) + " = " +
           n((e(1, 3) - e(3, 1)) / (4 * w)));
      line("z = (m21 - m12)/4w = (" + n(e(2, 1)) + " - " + p(e(1, 2)) + ")/" + n(4 * w) + " = " +
           n((e(2, 1) - e(1, 2)) / (4 * w)));
      return q;
    }
    const double w = std::sqrt(std::max(t4, 0.0)) / 2;
    line("w = sqrt(" + n(std::max(t4, 0.0)) + ")/2 = " + n(w) + " is not the largest component: the " +
         "rotation is near 180 degrees, and x = (m32 - m23)/4w would divide by 4w = " + n(4 * w) +
         (w > 0 ? ", multiplying the entries' rounding errors by " + n(1 / (4 * w))
                : ": 0/0 at exactly 180 degrees"));
    line("so the largest of 4w^2, 4x^2, 4y^2, 4z^2 is taken instead (Shepperd's method):");
    line("  4x^2 = 1 + m11 - m22 - m33 = " + n(x4) + ", 4y^2 = 1 - m11 + m22 - m33 = " + n(y4) +
         ", 4z^2 = 1 - m11 - m22 + m33 = " + n(z4));
    if (x4 >= y4 && x4 >= z4) {
      const double x = std::sqrt(x4) / 2;
      line("x = sqrt(" + n(x4) + ")/2 = " + n(x) + "; w = (m32 - m23)/4x = " +
           n((e(3, 2) - e(2, 3)) / (4 * x)) + ", y = (m12 + m21)/4x = " +
           n((e(1, 2) + e(2, 1)) / (4 * x)) + ", z = (m13 + m31)/4x = " +
           n((e(1, 3) + e(3, 1)) / (4 * x)));
    } else if (y4 >= z4) {
      const double y = std::sqrt(y4) / 2;
      line("y = sqrt(" + n(y4) + ")/2 = " + n(y) + "; w = (m13 - m31)/4y = " +
           n((e(1, 3) - e(3, 1)) / (4 * y)) + ", x = (m12 + m21)/4y = " +
           n((e(1, 2) + e(2, 1)) / (4 * y)) + ", z = (m23 + m32)/4y = " +
           n((e(2, 3) + e(3, 2)) / (4 * y)));
    } else {
      const double z = std::sqrt(z4) / 2;
      line("z = sqrt(" + n(z4) + ")/2 = " + n(z) + "; w = (m21 - m12)/4z = " +
           n((e(2, 1) - e(1, 2)) / (4 * z)) + ", x = (m13 + m31)/4z = " +
           n((e(1, 3) + e(3, 1)) / (4 * z)) + ", y = (m23 + m32)/4z = " +
           n((e(2, 3) + e(3, 2)) / (4 * z)));
    }
    return q;
  }

  UnitQuat read(Rep rep, std::span<const double> v) {
    switch (rep) {
      case Rep::euler: return euler(v);
      case Rep::quat: return quat(v);
      case Rep::mat: return mat(v);
      case Rep::axis: return axis(v);
      case Rep::rotvec: return rotvec(v);
      case Rep::mrp: return mrp(v);
      case Rep::all: break;  // (not offered by explain)
    }
    return {};
  }

  void write_matrix(const Quat& q) {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    line("the lecture's matrix of q = (w, x, y, z) = " + q4(q) + ":");
    line("  m11 = 1 - 2y^2 - 2z^2 = 1 - 2(" + n(y) + ")^2 - 2(" + n(z) + ")^2 = " + n(1 - 2 * y * y - 2 * z * z));
    line("  m12 = 2xy - 2wz = 2(" + n(x) + ")(" + n(y) + ") - 2(" + n(w) + ")(" + n(z) + ") = " + n(2 * x * y - 2 * w * z));
    line("  m13 = 2xz + 2wy = 2(" + n(x) + ")(" + n(z) + ") + 2(" + n(w) + ")(" + n(y) + ") = " + n(2 * x * z + 2 * w * y));
    line("  m21 = 2xy + 2wz = 2(" + n(x) + ")(" + n(y) + ") + 2(" + n(w) + ")(" + n(z) + ") = " + n(2 * x * y + 2 * w * z));
    line("  m22 = 1 - 2x^2 - 2z^2 = 1 - 2(" + n(x) + ")^2 - 2(" + n(z) + ")^2 = " + n(1 - 2 * x * x - 2 * z * z));
    line("  m23 = 2yz - 2wx = 2(" + n(y) + ")(" + n(z) + ") - 2(" + n(w) + ")(" + n(x) + ") = " + n(2 * y * z - 2 * w * x));
    line("  m31 = 2xz - 2wy = 2(" + n(x) + ")(" + n(z) + ") - 2(" + n(w) + ")(" + n(y) + ") = " + n(2 * x * z - 2 * w * y));
    line("  m32 = 2yz + 2wx = 2(" + n(y) + ")(" + n(z) + ") + 2(" + n(w) + ")(" + n(x) + ") = " + n(2 * y * z + 2 * w * x));
    line("  m33 = 1 - 2x^2 - 2y^2 = 1 - 2(" + n(x) + ")^2 - 2(" + n(y) + ")^2 = " + n(1 - 2 * x * x - 2 * y * y));
  }

  void write_euler(const UnitQuat& q) {
    const EulerOrder& o = c_.order;
    const EulerAngles e = quat_to_euler(o, q);
    line("angles of q = " + q4(q) + " in --order " + o.name() + " (the direct method of Bernardes " +
         "and Viollet, atan2 only):");
    if (o.intrinsic) {
      line("  intrinsic " + o.name() + " (a, b, c) is extrinsic " + EulerOrder{{o.axes[2], o.axes[1], o.axes[0]}, false}.name() +
           " (c, b, a): computed so, then written in reverse");
    }
    const std::array<int, 3> ext = o.intrinsic ? std::array<int, 3>{o.axes[2], o.axes[1], o.axes[0]} : o.axes;
    const EulerTerms t = euler_terms(ext, q);
    if (t.tait_bryan) {
      line("  a Tait-Bryan sequence, turned into a proper one: with i j k = " +
           std::string(kAxis[ext[0]]) + " " + kAxis[ext[1]] + " " + kAxis[ext[2]] + " and e = " +
           n(t.eps) + " (the sign of that permutation), a = w - q_j, b = q_i + e q_k, c = q_j + w, " +
           "d = e q_k - q_i");
    } else {
      line("  a proper sequence: a = w, b = q_i, c = q_j, d = e q_k (k the third axis, e the sign of i j k)");
    }
    line("  a = " + n(t.a) + ", b = " + n(t.b) + ", c = " + n(t.c) + ", d = " + n(t.d));
    const double mid = 2 * libm::atan2(libm::hypot(t.c, t.d), libm::hypot(t.a, t.b));
    line("  middle = 2 atan2(sqrt(c^2 + d^2), sqrt(a^2 + b^2))" +
         std::string(t.tait_bryan ? " - 90 degrees" : "") + " = " +
         deg(t.tait_bryan ? mid - kPi / 2 : mid));
    line("  atan2(b, a) = " + deg(libm::atan2(t.b, t.a)) + ", atan2(d, c) = " + deg(libm::atan2(t.d, t.c)) +
         ": first = their difference, third = their sum" + (t.tait_bryan ? " times e" : ""));
    if (e.gimbal_lock) {
      line("  the middle angle is singular (gimbal lock): only the sum or difference of the " +
           std::string("first and third is defined, and the third is set to 0"));
    }
    line("  = " + deg(e.angles.x) + ", " + deg(e.angles.y) + ", " + deg(e.angles.z));
  }

  void rows(const std::array<std::array<double, 3>, 3>& m) {
    for (const auto& row : m) line("    [" + n(row[0]) + ", " + n(row[1]) + ", " + n(row[2]) + "]");
  }

  // The representation's own values of q, the derivation shown; returns them.
  std::vector<double> write(Rep rep, const UnitQuat& q) {
    switch (rep) {
      case Rep::mat: write_matrix(q); break;
      case Rep::euler: write_euler(q); break;
      case Rep::axis:
      case Rep::rotvec: {
        const AxisAngle a = quat_to_axis_angle(q);
        const Quat cq = canonical(q);
        line("angle theta = 2 atan2(|u|, w) = 2 atan2(" + n(glm::length(Vec3(cq.x, cq.y, cq.z))) +
             ", " + n(cq.w) + ") = " + deg(a.angle) + ", axis = u / |u| = " + v3(a.axis));
        if (rep == Rep::rotvec) line("rotation vector = theta axis (radians)");
        break;
      }
      case Rep::mrp: {
        const Quat cq = canonical(q);
        line("modified Rodrigues parameters, the shortest (|p| <= 1): p = u / (1 + w) of q with w >= 0 = " +
             v3(Vec3(cq.x, cq.y, cq.z)) + " / (1 + " + n(cq.w) + ")");
        break;
      }
      case Rep::quat:
      case Rep::all: break;
    }
    std::vector<double> out;
    Notes notes;
    encode(rep, q, c_, out, notes);
    if (rep != Rep::all) line(std::string(rep_name(rep)) + " = " + list(out));
    return out;
  }

  const Convention& convention() const { return c_; }

 private:
  Convention c_;
};

// Which option set a convention: a flag given, else the preset's, for the steps' words.
std::string why(const CommonOptions& o, bool output, const std::string& flag) {
  if (output && !o.to_preset.empty()) return "--to-preset " + o.to_preset;
  if (!o.preset.empty()) return "--preset " + o.preset;
  return flag;
}

// A matrix's 3x3 rows as text.
void matrix_lines(Explainer& ex, std::span<const double> nine) {
  for (std::size_t r = 0; r < 3; ++r) ex.line("    [" + n(nine[r * 3]) + ", " + n(nine[r * 3 + 1]) + ", " + n(nine[r * 3 + 2]) + "]");
}

// How values listed under `c` (as written) stand against the representation's own (as
// RepInfo orders them): the step between, when there is one.
void listing(Explainer& ex, Rep rep, const Convention& c, std::span<const double> listed, std::span<const double> own_values,
             const CommonOptions& o, bool output) {
  const std::string dir = output ? "written" : "given";
  switch (rep) {
    case Rep::euler:
      if (!euler_listing_words(c).empty()) {
        std::string s = "the angles are " + dir + " " + euler_listing_words(c) + " (" +
                        why(o, output, output ? "--to-preset" : "--xyz-angles") +
                        "); in the sequence's order (" + c.order.name() + "):";
        for (std::size_t k = 0; k < 3; ++k) s += std::string(k ? "," : "") + " theta" + kAxis[c.order.axes[k]] + " = " + n(own_values[k]);
        ex.line(s);
      }
      break;
    case Rep::quat:
      if (c.scalar_last) {
        ex.line("the quaternion is " + dir + " x y z w (" + why(o, output, output ? "--to-scalar-last" : "--scalar-last") +
                "): " + list(listed) + (output ? " from (w, x, y, z) = (" : " is (w, x, y, z) = (") + list(own_values) + ")");
      }
      if (output && c.canonical) ex.line("--canonical: the sign with w >= 0 (q and -q are one rotation)");
      break;
    case Rep::mat:
      if (c.row_vectors || c.column_major || listed.size() == 16) {
        std::string how;
        if (listed.size() == 16) how += "as a 4x4 homogeneous matrix, ";
        if (c.row_vectors) how += "for row vectors (P' = P M: the transpose, " + why(o, output, output ? "--to-row-vectors" : "--row-vectors") + "), ";
        if (c.column_major) how += "column by column (" + why(o, output, output ? "--to-column-major" : "--column-major") + "), ";
        how.resize(how.size() - 2);
        ex.line("the matrix is " + dir + " " + how + ": " + list(listed) + (output ? "; it is, for column vectors:" : "; for column vectors it is:"));
        matrix_lines(ex, own_values);
      }
      break;
    case Rep::axis:
    case Rep::rotvec:
    case Rep::mrp:
    case Rep::all: break;
  }
}

std::string frame_words(const Frame& f) {
  std::string s = f.code + " (+x, +y, +z pointing";
  for (int k = 0; k < 3; ++k) s += std::string(k ? "," : "") + " " + f.code[static_cast<std::size_t>(k)];
  return s + ")";
}

// A rotation (or pose) of `values` read as `rep` under `conv`, as decode_pose() reads it,
// each step shown: in the reference frame when `conv` has a frame.
Pose read(Explainer& ex, Rep rep, std::span<const double> values, const Convention& conv, const CommonOptions& o) {
  Notes notes;
  const Pose result = decode_pose(rep, values, conv, notes);  // (refuses what the command refuses)
  Convention rotation = conv;
  rotation.pose = false;
  std::vector<double> listed(values.begin(), values.end());
  Vec3 t(0.0);
  if (conv.pose) {
    t = pose_translation_values(rep, values, conv);
    listed = pose_rotation_values(rep, values, conv);
    if (info(rep).matrix) rotation.row_vectors = rotation.column_major = rotation.homogeneous = false;
    ex.line("pose p' = R p + t: the translation t = " + v3(t) + ", then the rotation R:");
  }
  const std::vector<double> mine = canonical_values(rep, listed, rotation);
  listing(ex, rep, rotation, listed, mine, o, false);
  UnitQuat q = ex.read(rep, mine);
  if (conv.frame) {
    const Frame& f = *conv.frame;
    const Mat3& m = f.to_reference;
    ex.line(why(o, false, "--frame") + ": the values are in the frame " + frame_words(f) + "; in the reference frame RFU the rotation is M R M^T, for the");
    ex.line("  quaternion (w, P v) with P = det(M) M, M = [" + v3(m * Vec3(1, 0, 0)) + " " + v3(m * Vec3(0, 1, 0)) + " " +
            v3(m * Vec3(0, 0, 1)) + "] (columns): q = " + q4(result.q));
    if (conv.pose) ex.line("  and the translation M t = " + v3(result.t));
    q = result.q;
  }
  return Pose{q, result.t};
}

// Pose p (in the reference frame) written as `rep` under `out`, each step shown: what
// encode_pose() computes. The command writes the values themselves.
void write(Explainer& ex, Rep rep, const Pose& p, const Convention& out, const CommonOptions& o) {
  UnitQuat q = p.q;
  Vec3 t = p.t;
  if (out.frame) {
    const Frame& f = *out.frame;
    q = from_reference(f, p.q);
    t = glm::transpose(f.to_reference) * p.t;
    const std::string source = !o.to_frame.empty() ? "--to-frame" : why(o, true, "--frame");
    ex.line(source + ": the output is in the frame " + frame_words(f) + ", out of the reference frame M^T R M: q = " + q4(q) +
            (out.pose ? ", t = M^T t = " + v3(t) : ""));
  }
  Convention rotation = out;
  rotation.pose = false;
  rotation.frame.reset();
  Explainer written(rotation);
  if (rep == Rep::all) {  // every representation in turn
    for (Rep r : kAllParts) written.write(r, q);
    ex.text += written.text;
    return;
  }
  const std::vector<double> mine = written.write(rep, q);
  ex.text += written.text;
  if (out.pose && info(rep).matrix) rotation.row_vectors = rotation.column_major = rotation.homogeneous = false;
  std::vector<double> listed;
  Notes notes;
  encode(rep, q, rotation, listed, notes);
  listing(ex, rep, rotation, listed, mine, o, true);
  if (out.pose) ex.line("with the translation t = " + v3(t) + ", as the pose's values:");
}

UnitQuat rotation_of(Explainer& ex, Rep rep, std::span<const double> values, const Convention& conv,
                 const CommonOptions& o) {
  return read(ex, rep, values, conv, o).q;
}

}  // namespace

std::string explain_conversion(Rep from, Rep to, const Sides& s, std::span<const double> values) {
  Explainer ex(s.in);
  const bool plain = !s.in.frame && !s.out.frame && !s.in.pose && !s.out.pose;
  if (from == Rep::euler && to == Rep::mat && plain) {  // the lecture's matrix route
    Notes notes;
    const std::vector<double> mine = canonical_values(from, values, s.in);
    listing(ex, from, s.in, values, mine, s.options, false);
    ex.euler_matrix(mine);
    const UnitQuat q = decode(from, values, s.in, notes);
    std::vector<double> own_out, listed;
    Convention out = s.out;
    encode(Rep::mat, q, own(out), own_out, notes);
    encode(Rep::mat, q, out, listed, notes);
    ex.line("mat = " + list(own_out));
    listing(ex, to, out, listed, own_out, s.options, true);
    return ex.text;
  }
  if (to == Rep::euler && !s.out.order.proper() && (from == Rep::mat || from == Rep::quat) && plain) {
    // Tait-Bryan angles from the matrix entries the textbook way, then orient's own route.
    Explainer out(s.out);
    const std::vector<double> mine = canonical_values(from, values, s.in);
    if (from == Rep::quat) {
      Notes notes;
      const Mat3 m = quat_to_mat(decode(from, values, s.in, notes));
      out.line("the matrix of q (the lecture's formula) has the entries:");
      for (int i = 0; i < 3; ++i) {
        out.line("  [" + n(element(m, i, 0)) + ", " + n(element(m, i, 1)) + ", " + n(element(m, i, 2)) + "]");
      }
      out.extraction(m);
    } else {
      out.extraction(matrix_from_values(mine, own(s.in)));
    }
    out.line("the quaternion route, as orient computes it:");
    ex.text += out.text;
  }
  write(ex, to, read(ex, from, values, s.in, s.options), s.out, s.options);
  return ex.text;
}

std::string explain_inverse(Rep from, Rep to, const Sides& s, std::span<const double> values) {
  Explainer ex(s.in);
  const Pose p = read(ex, from, values, s.in, s.options);
  const Pose inv = inverse(p);
  ex.line("the inverse of q = " + q4(p.q) + " is its conjugate q* = (w, -x, -y, -z) = " + q4(inv.q) +
          " (R^T: the rotation undone)");
  if (s.in.pose) ex.line("and of the pose (R, t): (R^T, -R^T t), -R^T t = " + v3(inv.t));
  write(ex, to, inv, s.out, s.options);
  return ex.text;
}

std::string explain_compose(Rep from, Rep to, const Sides& s, std::span<const double> values, std::size_t size,
                            const std::optional<Pose>& left, const std::optional<Pose>& right) {
  Explainer ex(s.in);
  std::vector<Pose> factors;
  if (left) {
    ex.line("--left: q = " + q4(left->q));
    factors.push_back(*left);
  }
  for (std::size_t at = 0; at < values.size(); at += size) {
    ex.line("factor " + std::to_string(factors.size() + 1) + ":");
    factors.push_back(read(ex, from, values.subspan(at, size), s.in, s.options));
  }
  if (right) {
    ex.line("--right: q = " + q4(right->q));
    factors.push_back(*right);
  }
  Pose t = factors.front();
  for (std::size_t k = 1; k < factors.size(); ++k) {
    const Quat& q = t.q;
    const Quat& r = factors[k].q;
    const Vec3 u1(q.x, q.y, q.z), u2(r.x, r.y, r.z);
    ex.line("q1 q2 = (s1 s2 - u1.u2, s1 u2 + s2 u1 + u1 x u2) with s1 = " + n(q.w) + ", u1 = " + v3(u1) + ", s2 = " +
            n(r.w) + ", u2 = " + v3(u2) + ":");
    ex.line("  s1 s2 - u1.u2 = " + n(q.w * r.w) + " - " + n(glm::dot(u1, u2)) + " = " + n(q.w * r.w - glm::dot(u1, u2)));
    ex.line("  s1 u2 + s2 u1 + u1 x u2 = " + v3(q.w * u2) + " + " + v3(r.w * u1) + " + " + v3(glm::cross(u1, u2)));
    t = compose(t, factors[k]);
    ex.line("  = " + q4(t.q) + " (the rightmost rotation is applied first)");
    if (s.in.pose) ex.line("  and t = R1 t2 + t1 = " + v3(t.t));
  }
  t.q = normalize(t.q);
  write(ex, to, t, s.out, s.options);
  return ex.text;
}

std::string explain_rotate(Rep from, const Sides& s, std::span<const double> values, const std::optional<Pose>& by) {
  Explainer ex(s.in);
  const std::size_t rot = values.size() - 3;
  const Pose t = by ? *by : read(ex, from, values.first(rot), s.in, s.options);
  if (by) ex.line("--by: q = " + q4(t.q));
  Vec3 p(values[rot], values[rot + 1], values[rot + 2]);
  if (s.in.frame) {
    p = s.in.frame->to_reference * p;
    ex.line("the point in the reference frame: M p = " + v3(p));
  }
  const Quat& q = t.q;
  const Vec3 u(q.x, q.y, q.z);
  const double w = q.w;
  ex.line("R_q(p) = q p q^-1 = (0, (s^2 - u.u) v + 2u (u.v) + 2s (u x v)) with s = " + n(w) + ", u = " + v3(u) +
          ", p = (0, v), v = " + v3(p) + ":");
  ex.line("  s^2 - u.u = " + n(w * w) + " - " + n(glm::dot(u, u)) + " = " + n(w * w - glm::dot(u, u)));
  ex.line("  u.v = " + n(glm::dot(u, p)) + ", u x v = " + v3(glm::cross(u, p)));
  ex.line("  (s^2 - u.u) v = " + v3((w * w - glm::dot(u, u)) * p) + ", 2u (u.v) = " + v3(2 * glm::dot(u, p) * u) +
          ", 2s (u x v) = " + v3(2 * w * glm::cross(u, p)));
  Vec3 r = transform(t, p);
  ex.line("v' = " + v3(rotate(t.q, p)) + (s.in.pose ? ", plus t = " + v3(t.t) + ": " + v3(r) : ""));
  if (s.out.frame) {
    r = glm::transpose(s.out.frame->to_reference) * r;
    ex.line("in the output's frame " + s.out.frame->code + ": M^T v' = " + v3(r));
  }
  return ex.text;
}

std::string explain_swing_twist(Rep from, Rep to, const Sides& s, std::span<const double> values, const Vec3& axis,
                                bool twist_angle) {
  Explainer ex(s.in);
  const Pose p = read(ex, from, values, s.in, s.options);
  const SwingTwist st = swing_twist(p.q, axis);  // the command's own step
  const Quat q = p.q->w < 0 ? -p.q.quat() : p.q.quat();
  if (p.q->w < 0) ex.line("q and -q are one rotation: q = " + q4(q) + ", with w >= 0");
  const double along = q.x * axis.x + q.y * axis.y + q.z * axis.z;
  ex.line("the twist axis a = " + v3(axis) + (s.in.frame ? " (in the reference frame)" : "") + ": v.a = " + n(along) +
          ", t = |(w, v.a)| = " + n(libm::hypot(q.w, along)));
  if (st.singular) {
    ex.line("t = 0: the swing is a half turn about an axis perpendicular to a, and every twist fits: twist = (1, 0, 0, 0), "
            "swing = q");
  } else {
    const bool degrees = s.out.unit == AngleUnit::degrees;
    ex.line("twist = (w, (v.a) a) / t = " + q4(st.twist) + ", a turn of 2 atan2(v.a, w) = " +
            n(degrees ? st.angle * 180 / kPi : st.angle) + (degrees ? " degrees" : " rad") + " about a");
    ex.line("swing = q twist^-1 = q (w, -x, -y, -z) of the twist = " + q4(st.swing) +
            " (its axis is perpendicular to a: R = swing twist, the twist applied first)");
  }
  if (twist_angle) return ex.text;
  ex.line("the swing:");
  write(ex, to, Pose{st.swing}, s.out, s.options);
  ex.line("the twist:");
  write(ex, to, Pose{st.twist}, s.out, s.options);
  return ex.text;
}

std::string explain_interp(Rep from, Rep to, const Sides& s, std::span<const double> values, double t,
                           const std::string& method) {
  Explainer ex(s.in);
  const std::size_t half = values.size() / 2;
  ex.line("keyframe A (at time 0):");
  const Pose a = read(ex, from, values.first(half), s.in, s.options);
  ex.line("keyframe B (at time 1):");
  Pose b = read(ex, from, values.subspan(half), s.in, s.options);
  Pose result{a.q, a.t + t * (b.t - a.t)};
  if (method == "step") {
    ex.line("--method step: each keyframe held until the next: at t = " + n(t) + ", " + (t < 1 ? "A" : "B"));
    result.q = t < 1 ? a.q : b.q;
  } else if (method == "euler") {
    const std::vector<double> ea = canonical_values(from, values.first(half), s.in),
                              eb = canonical_values(from, values.subspan(half), s.in);
    std::vector<double> e(3);
    for (std::size_t k = 0; k < 3; ++k) e[k] = ea[k] + t * (eb[k] - ea[k]);
    ex.line("--method euler: each angle linearly, the lecture's way: (1 - t) A + t B = " + list(e) + " at t = " + n(t));
    Notes notes;
    Convention rotation = s.in;
    rotation.pose = false;
    rotation.xyz_angles = false;
    rotation.negated_axes = 0;
    result.q = decode(Rep::euler, e, rotation, notes);
  } else {
    double dot = glm::dot(a.q.quat(), b.q.quat());
    ex.line("q1.q2 = w1 w2 + x1 x2 + y1 y2 + z1 z2 = " + n(dot));
    if (dot < 0) {
      b.q = -b.q;
      dot = -dot;
      ex.line("q1.q2 < 0: q2 and -q2 are the same rotation, and -q2 is the shorter arc: q2 = " + q4(b.q) +
              ", q1.q2 = " + n(dot));
    } else if (dot == 0) {
      ex.line("q1.q2 = 0: the two are 180 degrees apart and neither arc is shorter; q2 is kept (three.js, glTF)");
    }
    if (method == "nlerp") {
      ex.line("nlerp(q1, q2, t) = ((1 - t) q1 + t q2) / |(1 - t) q1 + t q2| with t = " + n(t) + ": " +
              q4((1 - t) * a.q.quat() + t * b.q.quat()) + " normalised");
      result.q = nlerp(a.q, b.q, t);
    } else {
      // Omega as slerp computes it: atan2(|v|, w) of q1^-1 q2, whose w is q1.q2 (the same
      // angle as acos(q1.q2), and never 0 while q1^-1 q2 turns at all).
      const Quat d = product(conjugate(a.q), b.q);
      const double turn = glm::length(Vec3(d.x, d.y, d.z));
      const double omega = libm::atan2(turn, d.w);
      ex.line("Omega = acos(q1.q2) = " + ex.deg(omega) + " (half the angle between the rotations)");
      if (turn == 0) {
        ex.line("sin Omega = 0: the rotations are the same, and so is every point between them");
      } else {
        const double w1 = libm::sin((1 - t) * omega) / libm::sin(omega), w2 = libm::sin(t * omega) / libm::sin(omega);
        ex.line("slerp(q1, q2, t) = sin((1 - t) Omega)/sin Omega q1 + sin(t Omega)/sin Omega q2 with t = " + n(t) + ":");
        ex.line("  weights " + n(w1) + " and " + n(w2));
        ex.line("  = " + q4(w1 * a.q.quat() + w2 * b.q.quat()));
      }
      result.q = slerp(a.q, b.q, t);
    }
  }
  if (s.in.pose) ex.line("the translation linearly: (1 - t) t1 + t t2 = " + v3(result.t));
  write(ex, to, result, s.out, s.options);
  ex.line("interp writes the time, then the rotation:");
  return ex.text;
}

std::string explain_check(Rep expected, Rep given, const Sides& s, std::span<const double> values, std::size_t split) {
  Explainer ex(s.in);
  ex.line("the expected rotation (" + std::string(rep_name(expected)) + "):");
  const UnitQuat a = rotation_of(ex, expected, values.first(split), s.in, s.options);
  ex.line("as a quaternion: q1 = " + q4(a));
  Convention rotation = s.in;
  rotation.pose = false;
  Notes notes;
  try {
    ex.line("the answer (" + std::string(rep_name(given)) + "):");
    const UnitQuat b = rotation_of(ex, given, values.subspan(split), s.in, s.options);
    const double dot = glm::dot(a.quat(), b.quat());
    ex.line("as a quaternion: q2 = " + q4(b));
    ex.line("<q1, q2> = " + n(dot) + "; q and -q are the same rotation, so the angle between them is");
    ex.line("angle = 2 acos |<q1, q2>| = " + n(2 * libm::acos(std::min(1.0, std::abs(dot))) * 180 / kPi) + " degrees");
  } catch (const InvalidValue& e) {
    ex.line(std::string("it is no rotation: ") + e.what());
  }
  ex.line("the verdict:");
  return ex.text;
}

void setup_explain(CLI::App& app, Context&) {
  CLI::App* cmd = app.add_subcommand(
      "explain", "Show the worked steps of a command, the lecture's formulas with the numbers");
  cmd->allow_extras();
  cmd->footer(
      "Usage: orient explain COMMAND [its options and values]: the command runs as it always\n"
      "does, with its own options, after the worked steps of its path: the values as listed\n"
      "under its conventions (--preset, --xyz-angles, --scalar-last, the matrix flags), the\n"
      "conversion by the lecture's formulas, the frames, the output's listing. Its last line\n"
      "is the command's output. COMMAND: convert and every <a>2<b>, inverse, compose, rotate,\n"
      "interp (two rotations and one --at time), check.\n\n"
      "Example (the lecture's pitch: 45 degrees about x):\n"
      "  $ orient explain axis2quat 1 0 0 45\n"
      "  axis (1, 0, 0), angle theta = 45 degrees\n"
      "  unit axis u = axis / |axis| = (1, 0, 0); theta/2: cos = 0.92388, sin = 0.382683\n"
      "  q = (cos(theta/2), sin(theta/2) u)\n"
      "  quat = 0.92388 0.382683 0 0\n"
      "  0.9238795325112867 0.3826834323650898 0 0\n");
  cmd->callback([] { throw UsageError("explain takes a command and its values: orient explain euler2quat 30 45 60"); });
}

}  // namespace orient::cli
