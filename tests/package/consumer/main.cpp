// A project of its own using orient's library through find_package(orient).
#include <cstdio>

#include "core/euler.hpp"
#include "core/quaternion.hpp"

int main() {
  const orient::Quat q = orient::euler_to_quat(*orient::parse_euler_order("xyz"), {45, 45, 45},
                                               orient::AngleUnit::degrees);
  std::printf("%.6f %.6f %.6f %.6f\n", q.w, q.x, q.y, q.z);  // the lecture's R(45, 45, 45)
}
