#include "core/frame.hpp"

#include <array>
#include <cctype>


namespace orient {

namespace {

struct Direction {
  char letter;
  int family;  // 0: body (R L U D F B), 1: world (E W N S U D)
  Vec3 v;      // in the reference frame: x right, y forward, z up
};

constexpr int kBoth = 2;  // U and D belong to both families

const std::array<Direction, 10> kDirections = {{
    {'R', 0, {1, 0, 0}},     {'L', 0, {-1, 0, 0}},    {'F', 0, {0, 1, 0}},  {'B', 0, {0, -1, 0}},
    {'U', kBoth, {0, 0, 1}}, {'D', kBoth, {0, 0, -1}}, {'E', 1, {1, 0, 0}},  {'W', 1, {-1, 0, 0}},
    {'N', 1, {0, 1, 0}},     {'S', 1, {0, -1, 0}},
}};

}  // namespace

std::span<const std::string_view> named_frames() {
  static constexpr std::string_view kNamed[] = {"LUF", "RUB", "RUF", "LBU", "RFU", "RDF", "FLU", "FRD", "FRU", "ENU", "NED"};
  return kNamed;
}

std::optional<Frame> parse_frame(std::string_view code) {
  if (code.size() != 3) return std::nullopt;
  Frame f;
  int family = kBoth;
  for (int axis = 0; axis < 3; ++axis) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(code[static_cast<std::size_t>(axis)])));
    const Direction* d = nullptr;
    for (const Direction& k : kDirections) {
      if (k.letter == c) d = &k;
    }
    if (d == nullptr) return std::nullopt;
    if (d->family != kBoth) {
      if (family != kBoth && family != d->family) return std::nullopt;  // RFN: two families
      family = d->family;
    }
    f.to_reference[axis] = d->v;  // GLM: column `axis` is where this frame's axis points
    f.code += c;
  }
  const double det = glm::determinant(f.to_reference);
  if (det == 0) return std::nullopt;  // two letters on one axis (RLU)
  f.proper = det * f.to_reference;
  return f;
}

UnitQuat to_reference(const Frame& f, const UnitQuat& q) {
  // Conjugating (w, v) by a rotation P gives (w, P v); M R M^T = P R P^T.
  const Vec3 v = f.proper * Vec3(q->x, q->y, q->z);
  return UnitQuat::assume({q->w, v.x, v.y, v.z});
}

UnitQuat from_reference(const Frame& f, const UnitQuat& q) {
  const Vec3 v = glm::transpose(f.proper) * Vec3(q->x, q->y, q->z);
  return UnitQuat::assume({q->w, v.x, v.y, v.z});
}

UnitQuat change_frame(const UnitQuat& q, const Frame& from, const Frame& to) {
  return from_reference(to, to_reference(from, q));
}

Vec3 change_frame(const Vec3& p, const Frame& from, const Frame& to) {
  return glm::transpose(to.to_reference) * (from.to_reference * p);
}

}  // namespace orient
