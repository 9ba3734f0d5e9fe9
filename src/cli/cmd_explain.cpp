// explain COMMAND VALUES: the worked steps of a conversion in the lecture's notation, with
// the numbers substituted. The steps are computed here with the lecture's formulas; the
// results are the core's, so what is explained is what orient computes.
#include <cmath>
#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <string>

#include "cli/check.hpp"
#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "core/axis_angle.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/interpolate.hpp"
#include "core/matrix.hpp"
#include "core/quaternion.hpp"
#include "io/number.hpp"
#include "io/text.hpp"

namespace orient::cli {

namespace {

struct ExplainOptions {
  CommonOptions common;
  std::string command;
  Rep from = Rep::quat;  // convert and check
  Rep to = Rep::quat;
  Rep given = Rep::quat;  // check: the answer's (default: the --from)
};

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
const char* kAxis[3] = {"x", "y", "z"};

class Explainer {
 public:
  Explainer(const Convention& conv) : c_(conv) {}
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
    if (c_.row_vectors) line("--row-vectors writes the transpose (P' = P M^T)");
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
         deg(std::asin(std::clamp(sb, -1.0, 1.0))));
    if (std::abs(sb) > 1 - 1e-12) {
      line("  cos b = 0: gimbal lock; a and c are not determined apart (only their " +
           std::string(sb > 0 ? "difference" : "sum") + "): the quaternion route below sets the third to 0");
      return;
    }
    line("  a = atan2(" + es + name(k, j) + ", " + name(k, k) + ") = atan2(" + n(e * r(k, j)) + ", " + n(r(k, k)) +
         ") = " + deg(std::atan2(e * r(k, j), r(k, k))));
    line("  c = atan2(" + es + name(j, i) + ", " + name(i, i) + ") = atan2(" + n(e * r(j, i)) + ", " + n(r(i, i)) +
         ") = " + deg(std::atan2(e * r(j, i), r(i, i))));
  }

  // euler -> quaternion, the product of the factor quaternions.
  Quat euler(std::span<const double> v) {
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
    Quat f[3];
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
    const Quat bc = product(f[b], f[c]);
    line("  " + name(b) + " " + name(c) + " = " + q4(bc));
    const Quat q = euler_to_quat(o, Vec3(v[0], v[1], v[2]), c_.unit);
    line("  " + name(a) + " (" + name(b) + " " + name(c) + ") = " + q4(product(f[a], bc)));
    return q;
  }

  Quat quat(std::span<const double> v) {
    const Quat raw = c_.scalar_last ? Quat(v[3], v[0], v[1], v[2]) : Quat(v[0], v[1], v[2], v[3]);
    const double len = norm(raw);
    line(std::string("quaternion q = (w, x, y, z) = ") + q4(raw) +
         (c_.scalar_last ? " (given x y z w, --scalar-last)" : ""));
    const Quat q = normalize(raw);
    if (std::abs(len - 1) > 1e-12) {
      line("|q| = sqrt(w^2 + x^2 + y^2 + z^2) = " + n(len) + ": a rotation needs |q| = 1, so q / |q| = " + q4(q));
    }
    return q;
  }

  Quat axis(std::span<const double> v) {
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

  Quat rotvec(std::span<const double> v) {
    const Vec3 r(v[0], v[1], v[2]);
    line("rotation vector r = " + v3(r) + ": angle theta = |r| = " + n(glm::length(r)) +
         " rad about u = r / |r|; q = (cos(theta/2), sin(theta/2) u)");
    return rotvec_to_quat(r);
  }

  Quat mat(std::span<const double> v) {
    Notes notes;
    const Quat q = decode(Rep::mat, v, c_, notes);
    Mat3 m = quat_to_mat(q);  // the rotation used (after any projection)
    const Mat3 given = matrix_from_values(v, c_);
    line("matrix M (acting on column vectors, p' = M p)" +
         std::string(c_.row_vectors ? ", the transpose of the row-vector matrix given" : "") + ":");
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

  Quat read(Rep rep, std::span<const double> v) {
    switch (rep) {
      case Rep::euler: return euler(v);
      case Rep::quat: return quat(v);
      case Rep::mat: return mat(v);
      case Rep::axis: return axis(v);
      case Rep::rotvec: return rotvec(v);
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
    if (c_.row_vectors) line("--row-vectors writes the transpose (P' = P M^T)");
  }

  void write_euler(const Quat& q) {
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
    const double mid = 2 * std::atan2(std::hypot(t.c, t.d), std::hypot(t.a, t.b));
    line("  middle = 2 atan2(sqrt(c^2 + d^2), sqrt(a^2 + b^2))" +
         std::string(t.tait_bryan ? " - 90 degrees" : "") + " = " +
         deg(t.tait_bryan ? mid - kPi / 2 : mid));
    line("  atan2(b, a) = " + deg(std::atan2(t.b, t.a)) + ", atan2(d, c) = " + deg(std::atan2(t.d, t.c)) +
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

  // The values of q written as `rep`: the last line of every explanation.
  void result(Rep rep, const Quat& q) {
    std::vector<double> out;
    Notes notes;
    encode(rep, q, c_, out, notes);
    std::string s(rep_name(rep));  // (appended: GCC 12 warns falsely, -Wrestrict, on " " + string)
    s += " =";
    for (double v : out) s.append(" ").append(n(v));
    line(s);
  }

  void write(Rep rep, const Quat& q) {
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
      case Rep::quat:
      case Rep::all: break;
    }
    result(rep, q);
  }

 private:
  const Convention& c_;
};

struct Explained {
  Rep from, to;
  bool compose = false, rotate = false, interp = false, check = false;
};

Explained parse_command(const ExplainOptions& o) {
  const std::string& c = o.command;
  if (c == "convert") return {o.from, o.to};
  if (c == "compose") return {Rep::quat, Rep::quat, true, false};
  if (c == "rotate") return {Rep::quat, Rep::quat, false, true};
  if (c == "interp") return {Rep::quat, Rep::quat, false, false, true};
  if (c == "check") return {o.from, o.given, false, false, false, true};
  const std::size_t two = c.find('2');
  if (two != std::string::npos) {
    const auto a = parse_rep(c.substr(0, two)), b = parse_rep(c.substr(two + 1));
    if (a && b) return {*a, *b};
  }
  throw UsageError("explain: no such conversion '" + c +
                   "': give convert, compose, rotate, interp, check or one of euler2quat quat2mat mat2quat "
                   "euler2mat quat2euler mat2euler axis2quat quat2axis");
}

// explain check: both rotations as quaternions, the angle between them, then the verdict.
int explain_check(const ExplainOptions& o, const std::vector<std::string>& args) {
  const Convention conv = o.common.convention();
  int status = kSuccess;
  const std::string verdict = check_verdict(o.from, o.given, o.common, args, status);  // (validates)
  const io::Record rec = command_line_record(args, conv.unit);
  std::size_t split = 0;
  for (std::size_t c : value_counts(o.from, conv)) {
    if (c < rec.values.size() && takes_count(o.given, rec.values.size() - c, conv)) split = c;
  }
  const std::span<const double> v = rec.values;
  Notes notes;
  const Quat a = decode(o.from, v.first(split), conv, notes);
  std::string text = "the expected rotation (" + std::string(rep_name(o.from)) + ") as a quaternion: q1 = " + q4(a) + "\n";
  Quat b;
  bool rotation = true;
  try {
    b = decode(o.given, v.subspan(split), conv, notes);
  } catch (const InvalidValue& e) {
    rotation = false;
    text += std::string("the answer (") + std::string(rep_name(o.given)) + ") is no rotation: " + e.what() + "\n";
  }
  if (rotation) {
    const double dot = glm::dot(a, b);
    text += "the answer (" + std::string(rep_name(o.given)) + ") as a quaternion: q2 = " + q4(b) + "\n";
    text += "<q1, q2> = " + n(dot) + "; q and -q are the same rotation, so the angle between them is\n";
    text += "angle = 2 acos |<q1, q2>| = " + n(2 * std::acos(std::min(1.0, std::abs(dot))) * 180 / kPi) +
            " degrees\n";
  }
  text += "the verdict:\n" + verdict;
  std::fputs(text.c_str(), stdout);
  return status;
}

int run_explain(const ExplainOptions& o, const std::vector<std::string>& args) {
  const Convention conv = o.common.convention();
  const Explained what = parse_command(o);
  if (conv.pose && (what.compose || what.rotate || what.interp)) {
    throw UsageError("explain " + o.command + " does not take --pose yet: explain a conversion with it");
  }
  if (what.check) return explain_check(o, args);
  const io::Record rec = command_line_record(args, conv.unit);
  const std::vector<double>& v = rec.values;
  const bool ok = what.rotate    ? v.size() == 7
                  : what.interp  ? v.size() == 9
                  : what.compose ? v.size() >= 8 && v.size() % 4 == 0
                                 : takes_count(what.from, v.size(), conv);
  if (!ok) {
    throw UsageError("explain " + o.command + ": expected " +
                     (what.rotate    ? std::string("a quaternion then a point (7 values)")
                      : what.interp  ? std::string("two quaternions, then t (9 values)")
                      : what.compose ? std::string("two or more quaternions")
                                     : describe_values(what.from, conv)) +
                     ", found " + std::to_string(v.size()) + " values");
  }
  Convention rotation = conv;  // the Explainer speaks of rotations; a pose's t is said here
  rotation.pose = false;
  Explainer ex(rotation);
  try {
    for (double x : v) {
      if (!std::isfinite(x)) throw InvalidValue("not a finite number: " + n(x));
    }
    if (what.compose) {
      Quat q = ex.quat(std::span<const double>(v).first(4));
      for (std::size_t at = 4; at < v.size(); at += 4) {
        const Quat r = ex.quat(std::span<const double>(v).subspan(at, 4));
        const Vec3 u1(q.x, q.y, q.z), u2(r.x, r.y, r.z);
        ex.line("q1 q2 = (s1 s2 - u1.u2, s1 u2 + s2 u1 + u1 x u2) with s1 = " + n(q.w) + ", u1 = " +
                v3(u1) + ", s2 = " + n(r.w) + ", u2 = " + v3(u2) + ":");
        ex.line("  s1 s2 - u1.u2 = " + n(q.w * r.w) + " - " + n(glm::dot(u1, u2)) + " = " +
                n(q.w * r.w - glm::dot(u1, u2)));
        ex.line("  s1 u2 + s2 u1 + u1 x u2 = " + v3(q.w * u2) + " + " + v3(r.w * u1) + " + " +
                v3(glm::cross(u1, u2)));
        q = product(q, r);
        ex.line("  = " + q4(q) + " (the rightmost rotation is applied first)");
      }
      ex.write(Rep::quat, normalize(q));
    } else if (what.interp) {  // slerp, the lecture's formula
      const Quat a = ex.quat(std::span<const double>(v).first(4));
      Quat b = ex.quat(std::span<const double>(v).subspan(4, 4));
      const double t = v[8];
      double dot = glm::dot(a, b);
      ex.line("q1.q2 = w1 w2 + x1 x2 + y1 y2 + z1 z2 = " + n(dot));
      if (dot < 0) {
        b = -b;
        dot = -dot;
        ex.line("q1.q2 < 0: q2 and -q2 are the same rotation, and -q2 is the shorter arc: q2 = " + q4(b) +
                ", q1.q2 = " + n(dot));
      } else if (dot == 0) {
        ex.line("q1.q2 = 0: the two are 180 degrees apart and neither arc is shorter; q2 is kept (three.js, glTF)");
      }
      const double omega = std::acos(std::min(1.0, dot));
      ex.line("Omega = acos(q1.q2) = " + ex.deg(omega) + " (half the angle between the rotations)");
      if (std::sin(omega) < 1e-9) {
        ex.line("sin Omega = 0: the rotations are the same, and so is every point between them");
      } else {
        const double w1 = std::sin((1 - t) * omega) / std::sin(omega), w2 = std::sin(t * omega) / std::sin(omega);
        ex.line("slerp(q1, q2, t) = sin((1 - t) Omega)/sin Omega q1 + sin(t Omega)/sin Omega q2 with t = " + n(t) + ":");
        ex.line("  weights " + n(w1) + " and " + n(w2));
        ex.line("  = " + q4(w1 * a + w2 * b));
      }
      ex.result(Rep::quat, slerp(a, b, t));
    } else if (what.rotate) {
      const Quat q = ex.quat(std::span<const double>(v).first(4));
      const Vec3 p(v[4], v[5], v[6]);
      const Vec3 u(q.x, q.y, q.z);
      const double s = q.w;
      ex.line("R_q(p) = q p q^-1 = (0, (s^2 - u.u) v + 2u (u.v) + 2s (u x v)) with s = " + n(s) +
              ", u = " + v3(u) + ", p = (0, v), v = " + v3(p) + ":");
      ex.line("  s^2 - u.u = " + n(s * s) + " - " + n(glm::dot(u, u)) + " = " + n(s * s - glm::dot(u, u)));
      ex.line("  u.v = " + n(glm::dot(u, p)) + ", u x v = " + v3(glm::cross(u, p)));
      ex.line("  (s^2 - u.u) v = " + v3((s * s - glm::dot(u, u)) * p) + ", 2u (u.v) = " +
              v3(2 * glm::dot(u, p) * u) + ", 2s (u x v) = " + v3(2 * s * glm::cross(u, p)));
      ex.line("v' = " + v3(rotate(q, p)));
    } else if (conv.pose) {
      Notes notes;
      const Pose p = decode_pose(what.from, v, conv, notes);  // (checks the last row, a scale)
      const std::vector<double> r = pose_rotation_values(what.from, v, conv);
      ex.line("pose p' = R p + t: translation t = " + v3(p.t) + ", carried unchanged; the rotation:");
      const Quat q = ex.read(what.from, r);
      ex.write(what.to, q);
      std::vector<double> out;
      encode_pose(what.to, Pose{q, p.t}, conv, out, notes);
      std::string all;
      for (double x : out) all += (all.empty() ? "" : " ") + n(x);
      ex.line("pose = " + all);
    } else if (what.from == Rep::euler && what.to == Rep::mat) {  // the lecture's matrix route
      ex.euler_matrix(v);
      Notes notes;
      ex.result(Rep::mat, decode(Rep::euler, v, rotation, notes));
    } else if (what.to == Rep::euler && !rotation.order.proper() && (what.from == Rep::mat || what.from == Rep::quat)) {
      // Tait-Bryan angles from the matrix entries the textbook way, then orient's own route.
      Notes notes;
      const Quat q = decode(what.from, v, rotation, notes);
      if (what.from == Rep::quat) {
        ex.line("the matrix of q (the lecture's formula) has the entries:");
        const Mat3 m = quat_to_mat(q);
        for (int i = 0; i < 3; ++i) {
          ex.line("  [" + n(element(m, i, 0)) + ", " + n(element(m, i, 1)) + ", " + n(element(m, i, 2)) + "]");
        }
        ex.extraction(m);
      } else {
        ex.extraction(matrix_from_values(v, rotation));
      }
      ex.line("the quaternion route, as orient computes it:");
      ex.write(what.to, ex.read(what.from, v));
    } else {
      const Quat q = ex.read(what.from, v);
      ex.write(what.to, q);
    }
  } catch (const InvalidValue& e) {
    throw io::InputError({"command line", 0, 0}, e.what());
  }
  std::fputs(ex.text.c_str(), stdout);
  return kSuccess;
}

}  // namespace

void setup_explain(CLI::App& app, int& status) {
  auto opts = std::make_shared<ExplainOptions>();
  CLI::App* cmd = app.add_subcommand(
      "explain", "Show the worked steps of a conversion, the lecture's formulas with the numbers");
  cmd->allow_extras();
  cmd->add_option("command", opts->command,
                  "convert, compose, rotate, interp (two quaternions, then t), check, or euler2quat "
                  "quat2mat ... (any A2B)")
      ->type_name("COMMAND")
      ->required();
  add_rep_option(*cmd, "--from", opts->from, "convert, check: representation read (default quat)");
  CLI::Option* given = add_rep_option(*cmd, "--given", opts->given, "check: the answer's representation (default: the --from)");
  add_rep_option(*cmd, "--to", opts->to, "convert: representation written (default quat)");
  add_common_options(*cmd, opts->common);
  cmd->footer(
      "Values: those of the command explained, with the same convention flags.\n\n"
      "Example (the lecture's pitch: 45 degrees about x):\n"
      "  $ orient explain axis2quat 1 0 0 45\n"
      "  axis (1, 0, 0), angle theta = 45 degrees\n"
      "  unit axis u = axis / |axis| = (1, 0, 0); theta/2: cos = 0.92388, sin = 0.382683\n"
      "  q = (cos(theta/2), sin(theta/2) u)\n"
      "  quat = 0.92388 0.382683 0 0\n");
  cmd->callback([cmd, opts, given, &status] {
    if (given->count() == 0) opts->given = opts->from;
    status = run_explain(*opts, cmd->remaining());
  });
}

}  // namespace orient::cli
