// The floor: the simplest C++ loop that does the work of `orient euler2quat` on CSV, with
// no validation: read three doubles a line with std::from_chars, form the quaternion of
// R = Rz Ry Rx (degrees), write four doubles with std::to_chars. orient is measured
// against it.
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

int main() {
  std::vector<char> in(1 << 16);
  std::string out;
  std::size_t have = 0;
  constexpr double kHalfDegree = std::numbers::pi / 360;
  for (;;) {
    const ssize_t got = ::read(0, in.data() + have, in.size() - have);
    if (got <= 0) break;
    have += static_cast<std::size_t>(got);
    const char* p = in.data();
    const char* end = in.data() + have;
    for (;;) {
      const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
      if (nl == nullptr) break;
      double a[3];
      const char* q = p;
      for (double& v : a) {
        q = std::from_chars(q, nl, v).ptr + 1;  // skip the comma
      }
      const double cx = std::cos(a[0] * kHalfDegree), sx = std::sin(a[0] * kHalfDegree);
      const double cy = std::cos(a[1] * kHalfDegree), sy = std::sin(a[1] * kHalfDegree);
      const double cz = std::cos(a[2] * kHalfDegree), sz = std::sin(a[2] * kHalfDegree);
      const double quat[4] = {cz * cy * cx + sz * sy * sx, cz * cy * sx - sz * sy * cx,
                              cz * sy * cx + sz * cy * sx, sz * cy * cx - cz * sy * sx};
      char buf[32];
      for (int k = 0; k < 4; ++k) {
        if (k != 0) out += ',';
        out.append(buf, std::to_chars(buf, buf + sizeof buf, quat[k]).ptr);
      }
      out += '\n';
      p = nl + 1;
    }
    have = static_cast<std::size_t>(end - p);
    std::memmove(in.data(), p, have);
    if (out.size() >= (1 << 16)) {
      if (::write(1, out.data(), out.size()) < 0) return 4;
      out.clear();
    }
  }
  if (::write(1, out.data(), out.size()) < 0) return 4;
  return 0;
}
