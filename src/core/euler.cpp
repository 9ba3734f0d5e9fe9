#include "core/euler.hpp"

#include <array>
#include <cctype>
#include <utility>
#include <cmath>

#include "core/constants.hpp"
#include "core/libm.hpp"
#include "core/quaternion.hpp"

namespace orient {

namespace {

double wrap_angle(double a) {  // [-2pi, 2pi] -> (-pi, pi]
  if (a > kPi) return a - 2 * kPi;
  if (a <= -kPi) return a + 2 * kPi;
  return a;
}

// Extrinsic sequence i, j, k: R = R_k(t3) R_j(t2) R_i(t1). When the middle angle is
// singular only t1 + t3 (or t3 - t1) is defined: `zero_first` chooses which of t1, t3 is
// set to 0.
EulerAngles extrinsic_angles(std::array<int, 3> axes, const Quat& q, bool zero_first) {
  const EulerTerms t = euler_terms(axes, q);
  const double a = t.a, b = t.b, c = t.c, d = t.d, eps = t.eps;
  const bool proper = !t.tait_bryan;

  double middle = 2 * libm::atan2(libm::hypot(c, d), libm::hypot(a, b));  // [0, pi]
  const double half_sum = libm::atan2(b, a);
  const double half_diff = libm::atan2(d, c);
  const bool at_zero = std::abs(middle) <= kGimbalLockTolerance;
  const bool at_pi = std::abs(middle - kPi) <= kGimbalLockTolerance;

  double first, third;
  if (!at_zero && !at_pi) {
    first = half_sum - half_diff;
    third = half_sum + half_diff;
  } else if (zero_first) {  // only t1 + t3 (at 0) or t3 - t1 (at pi) is defined
    first = 0;
    third = at_zero ? 2 * half_sum : 2 * half_diff;
  } else {
    third = 0;
    first = at_zero ? 2 * half_sum : -2 * half_diff;
  }
  if (!proper) {
    third *= eps;
    middle -= kPi / 2;
  }
  return {Vec3(wrap_angle(first), middle, wrap_angle(third)), at_zero || at_pi};
}

}  // namespace

EulerTerms euler_terms(std::array<int, 3> axes, const Quat& q) {
  const auto i = static_cast<std::size_t>(axes[0]);
  const auto j = static_cast<std::size_t>(axes[1]);
  const bool proper = axes[0] == axes[2];
  const std::size_t k = proper ? 3 - i - j : static_cast<std::size_t>(axes[2]);
  // Sign of the permutation (i, j, k) of (0, 1, 2).
  const int ii = static_cast<int>(i), jj = static_cast<int>(j), kk = static_cast<int>(k);
  const double eps = static_cast<double>((ii - jj) * (jj - kk) * (kk - ii) / 2);
  const double e[3] = {q.x, q.y, q.z};
  // Tait-Bryan sequences become proper ones by a rotation of the quaternion's frame.
  if (proper) return {q.w, e[i], e[j], e[k] * eps, eps, false};
  return {q.w - e[j], e[i] + e[k] * eps, e[j] + q.w, e[k] * eps - e[i], eps, true};
}

std::string EulerOrder::name() const {
  std::string s;
  for (int a : axes) {
    const char letter = static_cast<char>('x' + a);
    s += intrinsic ? static_cast<char>(std::toupper(letter)) : letter;
  }
  return s;
}

std::optional<EulerOrder> parse_euler_order(std::string_view text) {
  // transforms3d's and ROS tf.transformations' axes: s (static: extrinsic) or r (rotating:
  // intrinsic), then the axes in the order the rotations are applied, the angles listed
  // in that order, as orient lists them: sxyz is xyz, rzyx is ZYX.
  if (text.size() == 4 && (text[0] == 's' || text[0] == 'r')) {
    std::optional<EulerOrder> order = parse_euler_order(text.substr(1));
    if (!order || order->intrinsic) return std::nullopt;  // (sXYZ: no such name)
    order->intrinsic = text[0] == 'r';
    return order;
  }
  if (text.size() != 3) return std::nullopt;
  EulerOrder order;
  const bool upper = std::isupper(static_cast<unsigned char>(text[0])) != 0;
  for (std::size_t n = 0; n < 3; ++n) {
    const char ch = text[n];
    if ((std::isupper(static_cast<unsigned char>(ch)) != 0) != upper) return std::nullopt;
    const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (lower < 'x' || lower > 'z') return std::nullopt;
    order.axes[n] = lower - 'x';
  }
  if (order.axes[0] == order.axes[1] || order.axes[1] == order.axes[2]) return std::nullopt;
  order.intrinsic = upper;
  return order;
}

const std::array<EulerOrder, 24>& all_euler_orders() {
  static const std::array<EulerOrder, 24> orders = [] {
    std::array<EulerOrder, 24> all{};
    const char* names[12] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                             "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
    for (std::size_t n = 0; n < 12; ++n) {
      all[n] = *parse_euler_order(names[n]);
      all[n + 12] = all[n];
      all[n + 12].intrinsic = true;
    }
    return all;
  }();
  return orders;
}

namespace {

// q <- r q for r = (cos a/2, sin a/2 e_K): the lecture's product for r's one non-zero
// component, (c w - s v_K, c v + s w e_K + s e_K x v).
template <std::size_t K>
void apply_axis(double& w, double (&v)[3], SinCos h) {
  constexpr std::size_t N = (K + 1) % 3, P = (K + 2) % 3;
  const double w0 = w, vk = v[K], vn = v[N], vp = v[P];
  w = h.cos * w0 - h.sin * vk;
  v[K] = h.cos * vk + h.sin * w0;
  v[N] = h.cos * vn - h.sin * vp;
  v[P] = h.cos * vp + h.sin * vn;
}

// The extrinsic sequence A, B, C: R = R_C R_B R_A. One template for every sequence,
// instantiated per axis triple so that the axes are known to the compiler (with runtime
// indices the quaternion lives in memory, and this is the hot path of euler2quat).
template <std::size_t A, std::size_t B, std::size_t C>
UnitQuat extrinsic_product(SinCos a, SinCos b, SinCos c) {
  double w = 1, v[3] = {0, 0, 0};
  apply_axis<A>(w, v, a);
  apply_axis<B>(w, v, b);
  apply_axis<C>(w, v, c);
  // The factors are rounded: (sqrt 1/2)^2 rounds to 0.5000000000000001. Normalising takes
  // such drift out (R(90, 90, 0) is exactly (0.5, 0.5, 0.5, -0.5)).
  return renormalize(Quat(w, v[0], v[1], v[2]));
}

using ProductFn = UnitQuat (*)(SinCos, SinCos, SinCos);
template <std::size_t... I>
constexpr std::array<ProductFn, sizeof...(I)> product_table(std::index_sequence<I...>) {
  return {&extrinsic_product<I / 9, (I / 3) % 3, I % 3>...};
}
constexpr auto kProducts = product_table(std::make_index_sequence<27>());

}  // namespace

UnitQuat euler_to_quat(const EulerOrder& order, const Vec3& angles, AngleUnit unit) {
  // Intrinsic (a, b, c) about i, j, k is extrinsic (c, b, a) about k, j, i: one product
  // order for both, so the two spellings give the same bits.
  const std::array<int, 3>& ax = order.axes;
  const SinCos h0 = sincos(angles[0] / 2, unit);
  const SinCos h1 = sincos(angles[1] / 2, unit);
  const SinCos h2 = sincos(angles[2] / 2, unit);
  if (order.intrinsic) {
    return kProducts[static_cast<std::size_t>(ax[2] * 9 + ax[1] * 3 + ax[0])](h2, h1, h0);
  }
  return kProducts[static_cast<std::size_t>(ax[0] * 9 + ax[1] * 3 + ax[2])](h0, h1, h2);
}

EulerAngles quat_to_euler(const EulerOrder& order, const UnitQuat& q) {
  if (!order.intrinsic) return extrinsic_angles(order.axes, q, /*zero_first=*/false);
  // Intrinsic (A, B, C) about i, j, k is extrinsic (C, B, A) about k, j, i. The written
  // third angle C is the extrinsic first, and that is the one set to 0 at gimbal lock.
  EulerAngles r = extrinsic_angles({order.axes[2], order.axes[1], order.axes[0]}, q,
                                   /*zero_first=*/true);
  std::swap(r.angles.x, r.angles.z);
  return r;
}

}  // namespace orient
