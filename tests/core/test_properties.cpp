// The generic property tester: every representation, all 24 Euler conventions, both matrix
// layouts, both quaternion orders, degrees and radians, over identity, tiny, random,
// near-180-degree, 180-degree and gimbal-lock rotations.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/quaternion.hpp"
#include "core/representation.hpp"
#include "support/reference.hpp"

using namespace orient;
using orient::test::kPi;

namespace {

constexpr double kRoundTrip = 1e-12;  // the contract: every round trip at 1e-12

struct Case {
  std::string name;
  UnitQuat q;
};

// Rotations that stress each conversion: identity, tiny, random, near and at 180 degrees,
// and the singular (gimbal-lock) and nearly singular angles of `order`.
std::vector<Case> cases(const EulerOrder& order) {
  std::vector<Case> all;
  std::mt19937_64 rng(42);
  all.push_back({"identity", test::unit(1, 0, 0, 0)});
  for (double tiny : {1e-15, 1e-9, 1e-5}) {
    all.push_back({"tiny " + std::to_string(tiny), test::from_axis(test::random_unit(rng), tiny)});
  }
  for (int n = 0; n < 40; ++n) all.push_back({"random", test::random_quat(rng)});
  for (double gap : {0.0, 1e-12, 1e-8, 1e-4}) {
    for (int n = 0; n < 4; ++n) {
      const Vec3 u = n < 3 ? Vec3(n == 0, n == 1, n == 2) : test::random_unit(rng);
      all.push_back({"180 - " + std::to_string(gap), test::from_axis(u, kPi - gap)});
    }
  }
  const std::vector<double> singular =
      order.proper() ? std::vector<double>{0, kPi} : std::vector<double>{kPi / 2, -kPi / 2};
  for (double mid : singular) {
    for (double off : {0.0, 1e-13, 1e-9, 1e-6}) {
      const double m = mid + (mid > 0 ? -off : off);
      all.push_back({"lock " + std::to_string(mid) + " off " + std::to_string(off),
                     euler_to_quat(order, Vec3(0.7, m, -0.4), AngleUnit::radians)});
    }
  }
  return all;
}

Convention convention_variant(const EulerOrder& order, int variant) {
  Convention c;
  c.order = order;
  c.unit = (variant & 1) ? AngleUnit::radians : AngleUnit::degrees;
  c.scalar_last = (variant & 2) != 0;
  c.row_vectors = (variant & 4) != 0;
  c.column_major = (variant & 8) != 0;
  c.homogeneous = (variant & 16) != 0;
  c.canonical = (variant & 2) != 0;
  return c;
}

}  // namespace

TEST_CASE("properties: every representation round-trips through the quaternion at 1e-12") {
  const EulerOrder order = GENERATE(from_range(all_euler_orders().begin(), all_euler_orders().end()));
  const int variant = GENERATE(range(0, 32));
  const Convention conv = convention_variant(order, variant);
  for (const Case& c : cases(order)) {
    for (const RepInfo& row : readable_reps()) {
      const Rep rep = row.rep;
      std::vector<double> values;
      Notes notes;
      encode(rep, c.q, conv, values, notes);
      Notes back_notes;
      const Quat back = decode(rep, values, conv, back_notes);
      INFO(order.name() << " variant " << variant << " " << c.name << " via " << rep_name(rep));
      CHECK(test::quat_gap(back, c.q) < kRoundTrip);
      CHECK(!back_notes.renormalised());
      CHECK(!back_notes.projected());
    }
  }
}

TEST_CASE("properties: euler -> mat -> euler keeps the rotation in all 24 conventions") {
  const EulerOrder order = GENERATE(from_range(all_euler_orders().begin(), all_euler_orders().end()));
  Convention conv;
  conv.order = order;
  conv.unit = AngleUnit::radians;
  for (const Case& c : cases(order)) {
    std::vector<double> angles, mat, again;
    Notes notes;
    encode(Rep::euler, c.q, conv, angles, notes);
    encode(Rep::mat, decode(Rep::euler, angles, conv, notes), conv, mat, notes);
    encode(Rep::euler, decode(Rep::mat, mat, conv, notes), conv, again, notes);
    INFO(order.name() << " " << c.name);
    CHECK(test::quat_gap(decode(Rep::euler, again, conv, notes), c.q) < kRoundTrip);
    // The matrix of the angles is the standard matrices' product.
    CHECK(test::mat_gap(test::euler_matrix(order, Vec3(angles[0], angles[1], angles[2])),
                        test::rows(mat[0], mat[1], mat[2], mat[3], mat[4], mat[5], mat[6], mat[7],
                                   mat[8])) < kRoundTrip);
  }
}

TEST_CASE("properties: compose with the inverse is the identity, both ways") {
  for (const Case& c : cases(*parse_euler_order("xyz"))) {
    INFO(c.name);
    CHECK(test::quat_gap(product(c.q, inverse(c.q)), Quat(1, 0, 0, 0)) < kRoundTrip);
    CHECK(test::quat_gap(product(conjugate(c.q), c.q), Quat(1, 0, 0, 0)) < kRoundTrip);
  }
}

TEST_CASE("properties: rotate keeps lengths and angles between points") {
  std::mt19937_64 rng(23);
  const Vec3 a(1, 2, 3), b(-0.5, 4, 0.25);
  for (const Case& c : cases(*parse_euler_order("ZYX"))) {
    const Vec3 ra = rotate(c.q, a), rb = rotate(c.q, b);
    INFO(c.name);
    CHECK(glm::length(ra) == Approx(glm::length(a)).epsilon(1e-14));
    CHECK(glm::dot(ra, rb) == Approx(glm::dot(a, b)).epsilon(1e-14));
    // Composition: rotating by q'q is rotating by q, then by q'.
    const UnitQuat q2 = test::random_quat(rng);
    const Vec3 twice = rotate(q2, ra), once = rotate(product(q2, c.q), a);
    CHECK(glm::length(twice - once) < 1e-13);
  }
}

TEST_CASE("properties: q and -q decode and encode as the same rotation") {
  const EulerOrder order = GENERATE(from_range(all_euler_orders().begin(), all_euler_orders().end()));
  Convention conv;
  conv.order = order;
  for (const Case& c : cases(order)) {
    for (const RepInfo& row : readable_reps()) {
      if (row.equivalence == Equivalence::sign) continue;  // (q and -q are written apart)
      const Rep rep = row.rep;
      std::vector<double> plus, minus;
      Notes notes;
      encode(rep, c.q, conv, plus, notes);
      encode(rep, -c.q, conv, minus, notes);
      INFO(order.name() << " " << c.name << " " << rep_name(rep));
      CHECK(test::quat_gap(decode(rep, plus, conv, notes), decode(rep, minus, conv, notes)) <
            kRoundTrip);
    }
  }
}
