#include "core/average.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "core/libm.hpp"
#include "core/matrix.hpp"
#include "core/quaternion.hpp"

namespace orient {

Eigen4 symmetric_eigen(const double in[4][4]) {
  double a[4][4], v[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) a[i][j] = in[i][j];
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) off += a[i][j] * a[i][j];
    if (off == 0) break;
    for (int p = 0; p < 4; ++p) {
      for (int q = p + 1; q < 4; ++q) {
        if (a[p][q] == 0) continue;
        // The rotation in the (p, q) plane that zeroes a[p][q] (Golub and Van Loan 8.4).
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 4; ++k) {  // a = J^T a J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 4; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 4; ++k) {  // v = v J
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  int order[4] = {0, 1, 2, 3};
  std::sort(order, order + 4, [&](int x, int y) { return a[x][x] > a[y][y]; });
  Eigen4 e{};
  for (int c = 0; c < 4; ++c) {
    e.values[c] = a[order[c]][order[c]];
    for (int k = 0; k < 4; ++k) e.vectors[k][c] = v[k][order[c]];
  }
  return e;
}

namespace {

UnitQuat largest(const Eigen4& e) {
  const UnitQuat q = normalize({e.vectors[0][0], e.vectors[1][0], e.vectors[2][0], e.vectors[3][0]});
  return q->w < 0 ? UnitQuat::assume(-q.quat()) : q;
}

}  // namespace

void QuatMean::add(const UnitQuat& q, double weight, const Vec3& t) {
  if (weight > scale_) {  // everything so far in units of the new largest weight
    const double r = scale_ / weight;
    for (auto& row : m_)
      for (double& v : row) v *= r;
    t_ *= r;
    total_ *= r;
    scale_ = weight;
  }
  if (weight == 0) return;
  const double w = weight / scale_;  // (in (0, 1]: no sum can overflow)
  const double c[4] = {q->w, q->x, q->y, q->z};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m_[i][j] += w * c[i] * c[j];
  t_ += w * t;
  total_ += w;
}

UnitQuat QuatMean::mean() const { return largest(symmetric_eigen(m_)); }

double QuatMean::definiteness() const {
  const Eigen4 e = symmetric_eigen(m_);
  return (e.values[0] - e.values[1]) / total_;
}

namespace {

using Wide = VectorAlign::Wide;

Wide two_sum(double a, double b) {  // Knuth: s + e = a + b exactly
  const double s = a + b, v = s - a;
  return {s, (a - (s - v)) + (b - v)};
}
Wide product(double a, double b) {  // p + e = a b exactly (fma)
  const double p = a * b;
  return {p, std::fma(a, b, -p)};
}
Wide plus(Wide x, Wide y) {
  const Wide s = two_sum(x.hi, y.hi);
  return two_sum(s.hi, s.lo + x.lo + y.lo);
}
Wide times(Wide x, double b) {
  const Wide p = product(x.hi, b);
  return two_sum(p.hi, p.lo + x.lo * b);
}

}  // namespace

void VectorAlign::add(const Vec3& a, const Vec3& b, double weight) {
  for (int i = 0; i < 3; ++i) {
    const Wide wa = product(weight, a[i]);
    for (int j = 0; j < 3; ++j) {
      wa_[i][j] = plus(wa_[i][j], times(wa, a[j]));
      ws_[i][j] = plus(ws_[i][j], times(wa, b[j]));
    }
    wbb_ = plus(wbb_, times(product(weight, b[i]), b[i]));
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s_[i][j] += weight * a[i] * b[j];
  aa_ += weight * glm::dot(a, a);
  bb_ += weight * glm::dot(b, b);
  total_ += weight;
  if (pairs_++ == 0) {
    first_a_ = a;
    first_b_ = b;
  }
}

namespace {

// Horn's symmetric 4x4 matrix of S = sum w a b^T, whose largest eigenvector is the
// quaternion of the rotation taking the a_i to the b_i.
void horn(const double s[3][3], double n[4][4]) {
  const double xx = s[0][0], xy = s[0][1], xz = s[0][2], yx = s[1][0], yy = s[1][1], yz = s[1][2],
               zx = s[2][0], zy = s[2][1], zz = s[2][2];
  const double rows[4][4] = {{xx + yy + zz, yz - zy, zx - xz, xy - yx},
                             {yz - zy, xx - yy - zz, xy + yx, zx + xz},
                             {zx - xz, xy + yx, -xx + yy - zz, yz + zy},
                             {xy - yx, zx + xz, yz + zy, -xx - yy + zz}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) n[i][j] = rows[i][j];
}

}  // namespace

bool VectorAlign::unique() const {
  double n[4][4];
  horn(s_, n);
  const Eigen4 e = symmetric_eigen(n);
  const double scale = std::sqrt(aa_ * bb_);
  return scale > 0 && e.values[0] - e.values[1] > kAlignUndetermined * scale;
}

UnitQuat VectorAlign::rotation() const {
  if (!unique()) {  // the smallest rotation from the first a to the first b
    const Vec3 a = glm::normalize(first_a_), b = glm::normalize(first_b_);
    const double d = glm::dot(a, b);
    if (d < -1 + kOppositeDot) {  // opposite: a half turn about any axis perpendicular to a
      const Vec3 axis = glm::normalize(std::abs(a.x) > 0.9 ? glm::cross(a, Vec3(0, 1, 0)) : glm::cross(a, Vec3(1, 0, 0)));
      return UnitQuat::assume({0, axis.x, axis.y, axis.z});
    }
    const Vec3 c = glm::cross(a, b);
    return normalize(Quat(1 + d, c.x, c.y, c.z));
  }
  double n[4][4];
  horn(s_, n);
  return largest(symmetric_eigen(n));
}

double VectorAlign::rms(const UnitQuat& r) const {
  // sum w |b - R a|^2 = sum w a^T R^T R a + sum w |b|^2 - 2 sum w b . R a
  //                   = tr(R^T R A) + sum w |b|^2 - 2 tr(R S),
  // for the R written (not exactly orthogonal: R^T R is kept, not taken as I).
  const Mat3 m = quat_to_mat(r);
  Wide sum = wbb_;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Wide rtr;  // (R^T R)_ij
      for (int k = 0; k < 3; ++k) rtr = plus(rtr, product(element(m, k, i), element(m, k, j)));
      sum = plus(sum, times(wa_[i][j], rtr.hi));
      sum = plus(sum, times(wa_[i][j], rtr.lo));
      sum = plus(sum, times(ws_[j][i], -2 * element(m, i, j)));
    }
  }
  return std::sqrt(std::max(0.0, sum.hi + sum.lo) / total_);
}

double Random::uniform() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

UnitQuat Random::rotation() {
  const double u1 = uniform(), u2 = uniform(), u3 = uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const Quat q(a * libm::sin(2 * kPi * u2), a * libm::cos(2 * kPi * u2), b * libm::sin(2 * kPi * u3),
               b * libm::cos(2 * kPi * u3));
  return UnitQuat::assume(q.w < 0 ? -q : q);
}

}  // namespace orient
