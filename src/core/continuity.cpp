#include "core/continuity.hpp"

#include <array>
#include <cmath>

namespace orient {

Continuity::Continuity(Rep rep, const Convention& conv) : conv_(conv) {
  Convention rotation = conv;
  rotation.pose = false;
  std::ptrdiff_t at = conv.pose ? 3 : 0;  // after tx ty tz
  // The parts written (one, or every representation for `all`) and where each starts.
  const std::span<const Rep> parts = rep == Rep::all ? std::span<const Rep>(kAllParts) : std::span<const Rep>(&rep, 1);
  for (Rep part : parts) {
    switch (info(part).equivalence) {
      case Equivalence::sign: quat_at_ = at; break;
      case Equivalence::turns: euler_at_ = at; break;
      case Equivalence::none:  // (matrices are continuous already)
      case Equivalence::axis_turns:
      case Equivalence::reversed_vector:
      case Equivalence::shadow: break;  // (left as computed)
    }
    at += static_cast<std::ptrdiff_t>(output_count(part, rotation));
  }
}

void Continuity::apply(std::span<double> values) {
  if (previous_.size() == values.size()) {
    if (quat_at_ >= 0) quaternion(values.subspan(static_cast<std::size_t>(quat_at_), 4), std::span<const double>(previous_).subspan(static_cast<std::size_t>(quat_at_), 4));
    if (euler_at_ >= 0) euler(values.subspan(static_cast<std::size_t>(euler_at_), 3), std::span<const double>(previous_).subspan(static_cast<std::size_t>(euler_at_), 3));
  }
  previous_.assign(values.begin(), values.end());
}

void Continuity::quaternion(std::span<double> q, std::span<const double> before) const {
  double dot = 0;
  for (std::size_t k = 0; k < 4; ++k) dot += q[k] * before[k];
  if (dot < 0) {
    for (double& v : q) v = -v;
  }
}

void Continuity::euler(std::span<double> a, std::span<const double> before) const {
  const double half = conv_.unit == AngleUnit::degrees ? 180 : kPi, full = 2 * half;
  // The angles in sequence order, however listed.
  std::array<double, 3> first{}, old{};
  for (std::size_t n = 0; n < 3; ++n) {
    const EulerSlot s = euler_slot(conv_, n);
    first[n] = s.sign * a[s.at];
    old[n] = s.sign * before[s.at];
  }
  const std::array<double, 3> second = {first[0] + half, conv_.order.proper() ? -first[1] : half - first[1],
                                        first[2] + half};
  // Each angle by whole turns to within a half turn of the previous (Blender's
  // compatible_eul), and the distance of the triple from the previous.
  auto near = [&](std::array<double, 3> e, double& distance) {
    distance = 0;
    for (std::size_t n = 0; n < 3; ++n) {
      const double d = e[n] - old[n];
      if (d > half) {
        e[n] -= std::floor(d / full + 0.5) * full;
      } else if (d < -half) {
        e[n] += std::floor(-d / full + 0.5) * full;
      }
      distance += std::abs(e[n] - old[n]);
    }
    return e;
  };
  double d1 = 0, d2 = 0;
  const std::array<double, 3> e1 = near(first, d1), e2 = near(second, d2);
  const std::array<double, 3>& best = d1 > d2 ? e2 : e1;
  for (std::size_t n = 0; n < 3; ++n) {
    const EulerSlot s = euler_slot(conv_, n);
    a[s.at] = s.sign * best[n];
  }
}

}  // namespace orient
