#include "core/keyframes.hpp"

#include "core/interpolate.hpp"

namespace orient {

namespace {
constexpr std::string_view kMethodNames[] = {"slerp", "nlerp", "euler", "squad", "step"};  // InterpMethod's order
}

std::span<const std::string_view> method_names() {
  return kMethodNames;
}

std::optional<InterpMethod> parse_method(std::string_view name) {
  for (std::size_t k = 0; k < std::size(kMethodNames); ++k) {
    if (name == kMethodNames[k]) return static_cast<InterpMethod>(k);
  }
  return std::nullopt;
}

Segment::Segment(std::span<const Keyframe> window, std::size_t i, InterpMethod method, const EulerOrder& order,
                 AngleUnit unit, const Frame* frame)
    : w_(window), i_(i), method_(method), order_(order), unit_(unit), frame_(frame) {
  const Keyframe& ka = a();
  const Keyframe& kb = b();
  const Keyframe* prev = i > 0 ? &w_[i - 1] : nullptr;
  const Keyframe* next = i + 2 < w_.size() ? &w_[i + 2] : nullptr;
  const bool squad = method == InterpMethod::squad;
  sa_ = squad && prev != nullptr ? squad_tangent(prev->aligned, ka.aligned, kb.aligned, ka.t - prev->t, kb.t - ka.t)
                                 : ka.aligned;
  sb_ = squad && next != nullptr ? squad_tangent(ka.aligned, kb.aligned, next->aligned, kb.t - ka.t, next->t - kb.t)
                                 : kb.aligned;
}

UnitQuat Segment::rotation(double u) const {
  const Keyframe& ka = a();
  const Keyframe& kb = b();
  switch (method_) {
    case InterpMethod::slerp: return slerp(ka.aligned, kb.aligned, u);
    case InterpMethod::nlerp: return nlerp(ka.aligned, kb.aligned, u);
    case InterpMethod::euler: {  // the angles are the frame's, as the keyframes were given
      const UnitQuat q = euler_to_quat(order_, ka.angles + u * (kb.angles - ka.angles), unit_);
      return frame_ != nullptr ? to_reference(*frame_, q) : q;
    }
    case InterpMethod::step: return u < 1 ? ka.given : kb.given;  // (u = 1 is b itself)
    case InterpMethod::squad: return squad(ka.aligned, kb.aligned, sa_, sb_, u);
  }
  return ka.aligned;
}

template <class T, class Get>
T Segment::curve(double u, Get get) const {
  const Keyframe& ka = a();
  const Keyframe& kb = b();
  const double h = kb.t - ka.t;
  if (method_ == InterpMethod::step) return u < 1 ? get(ka) : get(kb);
  if (method_ != InterpMethod::squad) return get(ka) + u * (get(kb) - get(ka));
  const T chord = (get(kb) - get(ka)) / h;
  auto slope = [&](const Keyframe& p, const Keyframe& k, const Keyframe& n) {
    const double h0 = k.t - p.t, h1 = n.t - k.t;
    return ((get(k) - get(p)) / h0 * h1 + (get(n) - get(k)) / h1 * h0) / (h0 + h1);
  };
  const T ma = i_ > 0 ? slope(w_[i_ - 1], ka, kb) : chord;
  const T mb = i_ + 2 < w_.size() ? slope(ka, kb, w_[i_ + 2]) : chord;
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * get(ka) + (u3 - 2 * u2 + u) * h * ma + (-2 * u3 + 3 * u2) * get(kb) +
         (u3 - u2) * h * mb;
}

Vec3 Segment::position(double u) const {
  return curve<Vec3>(u, [](const Keyframe& k) { return k.pos; });
}

void Segment::extras(double u, std::vector<double>& out) const {
  out.clear();
  for (std::size_t j = 0; j < a().extra.size(); ++j) {
    out.push_back(curve<double>(u, [j](const Keyframe& k) { return k.extra[j]; }));
  }
}

std::optional<Vec3> Segment::angles(double u) const {
  if (method_ == InterpMethod::step) return u < 1 ? a().angles : b().angles;
  if (method_ != InterpMethod::euler) return std::nullopt;
  return a().angles + u * (b().angles - a().angles);
}

}  // namespace orient
