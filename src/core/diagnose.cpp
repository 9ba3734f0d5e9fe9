#include "core/diagnose.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/libm.hpp"
#include "core/pose.hpp"
#include "core/quaternion.hpp"

namespace orient {

namespace {

bool try_decode(Rep rep, std::span<const double> v, const Convention& c, UnitQuat& q) {
  Notes notes;
  try {
    q = decode(rep, v, c, notes);
    return true;
  } catch (const InvalidValue&) {
    return false;
  }
}

bool try_decode_pose(Rep rep, std::span<const double> v, const Convention& c, Pose& p) {
  Notes notes;
  try {
    p = decode_pose(rep, v, c, notes);
    return true;
  } catch (const InvalidValue&) {
    return false;
  }
}

// The flags, as typed, that give convention `c` for the representations in play.
std::string flags_of(const Convention& c, bool euler, bool angles, bool quat, bool mat) {
  std::string f;
  auto add = [&f](const std::string& s) { f += (f.empty() ? "" : " ") + s; };
  if (euler && c.order.name() != "xyz") add("--order " + c.order.name());
  if (angles && c.unit == AngleUnit::radians) add("--radians");
  if (quat && c.scalar_last) add("--scalar-last");
  if (mat && c.row_vectors) add("--row-vectors");
  if (mat && c.column_major) add("--column-major");
  return f;
}

}  // namespace

std::optional<std::string> not_a_rotation(Rep rep, std::span<const double> v, const Convention& conv,
                                          double rounding) {
  auto text = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", x);
    return std::string(buf);
  };
  const Constraint constraint = info(rep).constraint;
  if (constraint == Constraint::unit_norm) {
    double n2 = 0;
    for (double x : v) n2 += x * x;
    const double n = std::sqrt(n2);
    // Four components each off by `rounding`: |q| by at most 2 rounding.
    if (std::abs(n - 1) > 2 * rounding + kOrthogonalEpsilon) return "not a unit quaternion (|q| = " + text(n) + ")";
    return std::nullopt;
  }
  if (constraint != Constraint::orthogonal) return std::nullopt;
  Mat3 m;
  try {
    m = matrix_from_values(v, conv);
  } catch (const InvalidValue& e) {
    return std::string(e.what());
  }
  const double det = glm::determinant(m);
  // Entries each off by `rounding`: a column's dot products by at most 2 sqrt(3) rounding.
  const double tol = 2 * std::sqrt(3.0) * rounding + kOrthogonalEpsilon;
  double worst = 0;
  std::string what;
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      const double d = glm::dot(m[i], m[j]) - (i == j ? 1.0 : 0.0);  // GLM: m[i] is column i
      if (std::abs(d) > tol && std::abs(d) > worst) {
        worst = std::abs(d);
        what = i == j ? "column " + std::to_string(i + 1) + " has length " + text(std::sqrt(d + 1))
                      : "columns " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                            " are not orthogonal: dot " + text(d);
      }
    }
  }
  if (!what.empty()) return "not a rotation matrix (" + what + ")";
  if (det < 0) return "a reflection, not a rotation: determinant " + text(det);  // (orthogonal)
  return std::nullopt;
}

std::vector<Reading> slips(Rep rep, std::span<const double> v, const Convention& conv) {
  std::vector<Reading> out;
  const std::vector<std::string> names = field_names(rep, conv, v.size());
  auto add = [&](const std::string& slip, const std::vector<double>& values) {
    UnitQuat q;
    if (try_decode(rep, values, conv, q)) out.push_back({slip, q});
  };
  std::vector<double> w(v.begin(), v.end());
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (v[k] == 0) continue;
    w[k] = -v[k];
    add(names[k] + " with the wrong sign", w);
    w[k] = v[k];
  }
  for (std::size_t k = 0; k < v.size(); ++k) {
    for (std::size_t l = k + 1; l < v.size(); ++l) {
      if (v[k] == v[l]) continue;
      std::swap(w[k], w[l]);
      add(names[k] + " and " + names[l] + " swapped", w);
      std::swap(w[k], w[l]);
    }
  }
  if (info(rep).matrix && v.size() == 9) {  // a row or a column of the matrix as written
    for (int line = 0; line < 6; ++line) {
      const bool row = line < 3;
      const int at = line % 3;
      for (int k = 0; k < 3; ++k) {
        const std::size_t index = static_cast<std::size_t>(row ? at * 3 + k : k * 3 + at);
        w[index] = -v[index];
      }
      add(std::string(row ? "row " : "column ") + std::to_string(at + 1) + " with its signs changed", w);
      w.assign(v.begin(), v.end());
    }
  }
  return out;
}

std::optional<std::string> one_value_wrong(Rep rep, std::span<const double> v, const UnitQuat& want,
                                           const Convention& conv, double value_tolerance) {
  std::vector<double> e;
  Notes notes;
  encode(rep, want, conv, e, notes);
  if (e.size() != v.size()) return std::nullopt;
  const Equivalence same = info(rep).equivalence;
  if (same == Equivalence::sign) {  // the sign of the expected quaternion nearer the answer's
    double dot = 0;
    for (std::size_t k = 0; k < 4; ++k) dot += e[k] * v[k];
    if (dot < 0) {
      for (double& x : e) x = -x;
    }
  }
  const double turn = conv.unit == AngleUnit::degrees ? 360 : 2 * kPi;
  std::size_t wrong = v.size();
  for (std::size_t k = 0; k < v.size(); ++k) {
    double d = v[k] - e[k];
    if (same == Equivalence::turns) d = std::remainder(d, turn);
    if (std::abs(d) > value_tolerance) {
      if (wrong != v.size()) return std::nullopt;  // two or more
      wrong = k;
    }
  }
  if (wrong == v.size()) return std::nullopt;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", e[wrong]);
  return field_names(rep, conv, v.size())[wrong] + " is wrong: expected " + buf;
}

double degrees_apart(const UnitQuat& a, const UnitQuat& b) {
  return angle_between(a, b) * 180 / kPi;
}

std::vector<Reading> readings(Rep rep, std::span<const double> v, const Convention& conv) {
  std::vector<Reading> out;
  auto add = [&](const std::string& mistake, std::span<const double> values, const Convention& c) {
    UnitQuat q;
    if (try_decode(rep, values, c, q)) out.push_back({mistake, q});
  };
  add("", v, conv);
  if (out.empty()) return out;
  const UnitQuat as_given = out[0].q;
  for (const Misreading& m : info(rep).misreadings(v, conv)) add(m.mistake, m.values, m.conv);
  // Last, as the most general: for a matrix it is the transpose again.
  out.push_back({"the inverse (conjugate) of the rotation", conjugate(as_given)});
  return out;
}

double rounding_degrees(Rep rep, int decimals, const Convention& conv) {
  if (decimals <= 0) return 0;
  const double half = 0.5 * libm::ten_to_minus(decimals);  // the largest rounding of a value
  return info(rep).rounding_radians(half, conv) * 180 / kPi;
}

// The mistake may be in reading the answer's numbers, or the question's: both are tried.
// Then the slips no convention explains, when exactly one of them does: a sign, a swap,
// one value wrong.
Verdict judge(Rep expected_rep, std::span<const double> expected, Rep given_rep,
              std::span<const double> given, const Convention& conv, double tolerance) {
  const std::vector<Reading> answer = readings(given_rep, given, conv);
  const std::vector<Reading> question = readings(expected_rep, expected, conv);
  const UnitQuat want = question.at(0).q;
  Verdict v{answer.empty() ? 180 : degrees_apart(want, answer[0].q), false, "", 0};
  v.same = v.degrees <= tolerance;
  if (v.same) return v;
  auto note = [&](const std::string& mistake, double d) {
    if (v.mistake.empty()) {
      v.mistake = mistake;
      v.mistake_degrees = d;
    } else {
      v.mistake += "; or " + mistake;
    }
  };
  for (std::size_t k = 1; k < answer.size(); ++k) {  // every mistake that explains it
    const double d = degrees_apart(want, answer[k].q);
    if (d <= tolerance) note(answer[k].mistake, d);
  }
  for (std::size_t k = 1; !answer.empty() && k + 1 < question.size(); ++k) {  // (the inverse is tried)
    const double d = degrees_apart(question[k].q, answer[0].q);
    if (d <= tolerance) note("in the question's values, " + question[k].mistake, d);
  }
  if (!v.mistake.empty()) return v;
  std::vector<Reading> explains;  // (slips that make the same numbers count once)
  for (const Reading& r : slips(given_rep, given, conv)) {
    const bool seen = std::any_of(explains.begin(), explains.end(),
                                  [&](const Reading& e) { return degrees_apart(e.q, r.q) < kSameReadingDegrees; });
    if (degrees_apart(want, r.q) <= tolerance && !seen) explains.push_back(r);
  }
  if (explains.size() == 1) {
    note("a slip: " + explains.front().mistake, degrees_apart(want, explains.front().q));
  } else if (explains.empty()) {
    // In the values' own unit: degrees or radians for angles, else about radians.
    const bool angles = info(given_rep).uses_order;  // (Euler angles: every value an angle)
    const double value_tolerance =
        angles && conv.unit == AngleUnit::degrees ? tolerance : tolerance * kPi / 180;
    if (const auto wrong = one_value_wrong(given_rep, given, want, conv, value_tolerance)) {
      v.mistake = "a slip: " + *wrong;
      v.mistake_degrees = -1;  // (not a reading: no distance)
    }
  }
  return v;
}

// Poses: the rotations judged as rotations, and the translations by their distance. An
// answer that is the whole inverse pose (world-to-camera for camera-to-world) says so.
Verdict judge_pose(Rep expected_rep, std::span<const double> expected, Rep given_rep,
                   std::span<const double> given, const Convention& conv, double tolerance,
                   double distance_tolerance) {
  Convention rotation = conv;
  rotation.pose = false;
  Verdict v = judge(expected_rep, pose_rotation_values(expected_rep, expected, conv), given_rep,
                    pose_rotation_values(given_rep, given, conv), rotation, tolerance);
  Notes notes;
  const Pose e = decode_pose(expected_rep, expected, conv, notes), g = decode_pose(given_rep, given, conv, notes);
  v.distance = length(e.t - g.t);
  v.same = v.same && v.distance <= distance_tolerance;
  if (v.same) return v;
  const Pose inv = inverse(g);
  const double d = degrees_apart(e.q, inv.q), dist = length(e.t - inv.t);
  if (d <= tolerance && dist <= distance_tolerance && v.distance > distance_tolerance) {
    v.mistake = "the inverse pose, (R^T, -R^T t): world-to-camera for camera-to-world, or back";
    v.mistake_degrees = d;
  }
  return v;
}

namespace {

// The values listed under `conv` that stand for the same rotation as `e` (listed so): the
// forms an answer may take, each whole turn of an angle moved nearest the answer's.
std::vector<std::vector<double>> equivalents(Rep rep, const std::vector<double>& e, std::span<const double> given,
                                             const Convention& conv) {
  const double turn = conv.unit == AngleUnit::degrees ? 360 : 2 * kPi;
  const auto near = [&](double angle, double to) { return angle - turn * std::round((angle - to) / turn); };
  std::vector<std::vector<double>> forms = {e};
  const RepInfo& r = info(rep);
  switch (r.equivalence) {
    case Equivalence::sign: {
      std::vector<double> m = e;
      for (double& v : m) v = -v;
      forms.push_back(m);
      break;
    }
    case Equivalence::turns: {  // the sequence's two solutions, in sequence order, listed back
      const std::vector<double> own = canonical_values(rep, e, conv), answer = canonical_values(rep, given, conv);
      const double half = turn / 2;
      const std::vector<double> second = {own[0] + half, conv.order.proper() ? -own[1] : half - own[1], own[2] + half};
      forms.clear();
      for (const std::vector<double>& s : {own, second}) {
        std::vector<double> wrapped(3), listed(3);
        for (std::size_t k = 0; k < 3; ++k) wrapped[k] = near(s[k], answer[k]);
        r.list(wrapped.data(), conv, listed.data());
        forms.push_back(listed);
      }
      break;
    }
    case Equivalence::axis_turns:  // (u, t) = (-u, -t) = (-u, turn - t), each turned nearest
      forms = {e, {-e[0], -e[1], -e[2], -e[3]}, {-e[0], -e[1], -e[2], turn - e[3]}};
      for (std::vector<double>& f : forms) f[3] = near(f[3], given[3]);
      break;
    case Equivalence::reversed_vector: {  // r and the same turn the other way, r (1 - 2 pi / |r|)
      const double len = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
      if (len > 0) forms.push_back({e[0] * (1 - 2 * kPi / len), e[1] * (1 - 2 * kPi / len), e[2] * (1 - 2 * kPi / len)});
      break;
    }
    case Equivalence::shadow: {  // p and its shadow -p / |p|^2, the same rotation
      const double n2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
      if (n2 > 0) forms.push_back({-e[0] / n2, -e[1] / n2, -e[2] / n2});
      break;
    }
    case Equivalence::none: break;
  }
  return forms;
}

}  // namespace

RoundingVerdict judge_rounded(Rep rep, std::span<const double> given, int decimals, const UnitQuat& want,
                              const Convention& conv) {
  std::vector<double> e;
  Notes notes;
  encode(rep, want, conv, e, notes);
  RoundingVerdict best;
  if (e.size() != given.size()) return best;
  const double unit = libm::ten_to_minus(decimals);
  for (const std::vector<double>& f : equivalents(rep, e, given, conv)) {
    RoundingVerdict v{true, f, {}};
    for (std::size_t k = 0; k < f.size(); ++k) {
      const double rounded = std::round(f[k] / unit) * unit;  // the expected, to the places given
      if (std::abs(given[k] - rounded) > unit * (1 + kRoundingUnitSlack)) {
        v.right = false;
        v.wrong.push_back(k);
      }
    }
    if (best.expected.empty() || v.wrong.size() < best.wrong.size()) best = std::move(v);
  }
  return best;
}

std::vector<Interpretation> identify(Rep input_rep, std::span<const double> input,
                                     Rep answer_rep, std::span<const double> answer,
                                     double tolerance, bool pose, double distance_tolerance) {
  const RepInfo &in = info(input_rep), &out = info(answer_rep);
  const bool euler = in.uses_order || out.uses_order;
  const bool angles = in.uses_unit || out.uses_unit;
  const bool quat = in.uses_scalar_order || out.uses_scalar_order;
  const bool mat = in.matrix || out.matrix;
  std::vector<Interpretation> found;
  auto consider = [&](Convention c) {
    c.pose = pose;
    Pose a, b;
    if (!try_decode_pose(input_rep, input, c, a) || !try_decode_pose(answer_rep, answer, c, b)) return;
    const std::string flags = flags_of(c, euler, angles, quat, mat);
    for (bool inverse : {false, true}) {
      const Pose x = inverse ? orient::inverse(a) : a;
      const double d = degrees_apart(x.q, b.q);
      const double distance = pose ? length(x.t - b.t) : 0;
      if (d > tolerance || distance > distance_tolerance) continue;
      const bool seen = std::any_of(found.begin(), found.end(), [&](const Interpretation& i) {
        return i.flags == flags && i.inverse == inverse;
      });
      if (!seen) found.push_back({flags, inverse, d, distance});
    }
  };
  const std::vector<EulerOrder> orders =
      euler ? std::vector<EulerOrder>(all_euler_orders().begin(), all_euler_orders().end())
            : std::vector<EulerOrder>{EulerOrder{}};
  for (const EulerOrder& o : orders) {
    for (AngleUnit u : {AngleUnit::degrees, AngleUnit::radians}) {
      if (!angles && u == AngleUnit::radians) continue;
      for (bool sl : {false, true}) {
        if (!quat && sl) continue;
        for (int m = 0; m < (mat ? 3 : 1); ++m) {  // as written, --row-vectors, --column-major
          Convention c;
          c.order = o;
          c.unit = u;
          c.scalar_last = sl;
          c.row_vectors = m == 1;
          c.column_major = m == 2;
          consider(c);
        }
      }
    }
  }
  // For a matrix, --column-major reads as --row-vectors does, and transposing while
  // inverting the other side is the plain reading again: keep one spelling of each.
  auto strip = [](std::string f, const std::string& flag) {
    const std::size_t at = f.find(flag);
    if (at == std::string::npos) return f;
    f.erase(at, flag.size());
    while (f.find("  ") != std::string::npos) f.erase(f.find("  "), 1);
    while (!f.empty() && f.front() == ' ') f.erase(0, 1);
    while (!f.empty() && f.back() == ' ') f.pop_back();
    return f;
  };
  auto listed = [&](const std::string& flags, bool inverse) {
    return std::any_of(found.begin(), found.end(), [&](const Interpretation& i) {
      return i.flags == flags && i.inverse == inverse;
    });
  };
  const bool one_matrix = in.matrix != out.matrix;
  std::vector<Interpretation> kept;
  for (const Interpretation& i : found) {
    const bool column_major = i.flags.find("--column-major") != std::string::npos;
    const bool transposed = column_major || i.flags.find("--row-vectors") != std::string::npos;
    const std::string others = strip(i.flags, "--column-major");
    if (column_major && listed(others.empty() ? "--row-vectors" : others + " --row-vectors", i.inverse)) {
      continue;
    }
    if (transposed && i.inverse && one_matrix && !pose &&  // (a pose's t moves with the layout)
        listed(strip(strip(i.flags, "--column-major"), "--row-vectors"), false)) {
      continue;
    }
    kept.push_back(i);
  }
  found = std::move(kept);
  for (Interpretation& i : found) {
    const std::size_t rv = i.flags.find("--row-vectors");
    if (rv != std::string::npos) {
      i.flags.insert(rv + std::string("--row-vectors").size(), " (or --column-major)");
    }
  }
  auto words = [](const Interpretation& i) {
    return std::count(i.flags.begin(), i.flags.end(), '-') / 2 + (i.inverse ? 1 : 0);
  };
  std::stable_sort(found.begin(), found.end(), [&](const Interpretation& x, const Interpretation& y) {
    // Closest first; within rounding noise of each other, the fewest flags first.
    if (std::abs(x.degrees - y.degrees) > kSameReadingDegrees) return x.degrees < y.degrees;
    return words(x) < words(y);
  });
  return found;
}

}  // namespace orient
