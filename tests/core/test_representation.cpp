#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "core/errors.hpp"
#include "core/quaternion.hpp"
#include "core/representation.hpp"
#include "support/reference.hpp"

using namespace orient;

namespace {
std::vector<double> enc(Rep rep, const UnitQuat& q, const Convention& c = {}) {
  std::vector<double> out;
  Notes notes;
  encode(rep, q, c, out, notes);
  return out;
}
UnitQuat dec(Rep rep, std::vector<double> v, const Convention& c = {}) {
  Notes notes;
  return decode(rep, v, c, notes);
}
// 90 degrees about z: p' = M p with M = [[0,-1,0],[1,0,0],[0,0,1]].
const UnitQuat kRz90 = test::unit(std::sqrt(0.5), 0, 0, std::sqrt(0.5));
}  // namespace

TEST_CASE("encode mat: row-major, column vectors, --row-vectors and --column-major transpose") {
  const std::vector<double> m = enc(Rep::mat, kRz90);
  const std::vector<double> expected = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  const std::vector<double> transposed = {0, 1, 0, -1, 0, 0, 0, 0, 1};
  REQUIRE(m.size() == 9);
  for (std::size_t n = 0; n < 9; ++n) CHECK(m[n] == Approx(expected[n]).margin(1e-15));
  Convention rv;
  rv.row_vectors = true;
  Convention cm;
  cm.column_major = true;
  Convention both;
  both.row_vectors = both.column_major = true;
  const std::vector<double> a = enc(Rep::mat, kRz90, rv), b = enc(Rep::mat, kRz90, cm),
                            c = enc(Rep::mat, kRz90, both);
  for (std::size_t n = 0; n < 9; ++n) {
    CHECK(a[n] == Approx(transposed[n]).margin(1e-15));
    CHECK(b[n] == Approx(transposed[n]).margin(1e-15));
    CHECK(c[n] == Approx(expected[n]).margin(1e-15));
  }
}

TEST_CASE("encode mat --4x4: homogeneous with 0 0 0 1, and 16 values decode back") {
  Convention c;
  c.homogeneous = true;
  const std::vector<double> m = enc(Rep::mat, kRz90, c);
  const std::vector<double> expected = {0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  REQUIRE(m.size() == 16);
  for (std::size_t n = 0; n < 16; ++n) CHECK(m[n] == Approx(expected[n]).margin(1e-15));
  CHECK(test::quat_gap(dec(Rep::mat, m), kRz90) < 1e-15);
}

TEST_CASE("decode mat: a 4x4 with a translation is not a rotation") {
  std::vector<double> m = {1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  try {
    dec(Rep::mat, m);
    FAIL("no error");
  } catch (const InvalidValue& e) {
    CHECK(std::string(e.what()).find("m14") != std::string::npos);
    CHECK(e.value_index() == 3);
  }
}

TEST_CASE("decode quat: scalar first by default, x y z w with --scalar-last") {
  Convention sl;
  sl.scalar_last = true;
  CHECK(test::quat_gap(dec(Rep::quat, {0, 0, 0, 1}, sl), Quat(1, 0, 0, 0)) == 0);
  CHECK(test::quat_gap(dec(Rep::quat, {0, 0, 0, 1}), Quat(0, 0, 0, 1)) == 0);
  // A rotation of four distinct components (0.48^2 + 0.8^2 + 0.36^2 = 1), listed x y z w.
  const std::vector<double> out = enc(Rep::quat, test::unit(0.48, 0.8, 0, 0.36), sl);
  CHECK(out == std::vector<double>{0.8, 0, 0.36, 0.48});
}

TEST_CASE("decode quat: normalised, with the norm noted, rounding alone is not renormalised") {
  Notes notes;
  const Quat q = decode(Rep::quat, std::vector<double>{0, 0, 0, 2}, Convention{}, notes);
  CHECK(q.z == 1);
  CHECK(notes.quat_norm == 2);
  CHECK(notes.renormalised());
  Notes rounded;
  decode(Rep::quat, std::vector<double>{0.7071, 0, 0, 0.7071}, Convention{}, rounded);
  CHECK(!rounded.renormalised());
}

TEST_CASE("decode: a NaN, an infinity, a zero quaternion and a wrong count are invalid") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  try {
    dec(Rep::quat, {1, nan, 0, 0});
    FAIL("no error");
  } catch (const InvalidValue& e) {
    CHECK(e.value_index() == 1);
  }
  CHECK_THROWS_AS(dec(Rep::euler, {inf, 0, 0}), InvalidValue);
  CHECK_THROWS_WITH(dec(Rep::quat, {0, 0, 0, 0}), Catch::Contains("zero quaternion"));
  CHECK_THROWS_WITH(dec(Rep::quat, {1, 0, 0}), Catch::Contains("found 3"));
  CHECK_THROWS_WITH(dec(Rep::mat, {1, 0, 0, 0, 1, 0, 0, 0}), Catch::Contains("found 8"));
}

TEST_CASE("decode mat: a reflection, a singular and a far-from-orthogonal matrix are invalid") {
  CHECK_THROWS_WITH(dec(Rep::mat, {1, 0, 0, 0, 1, 0, 0, 0, -1}), Catch::Contains("reflection"));
  CHECK_THROWS_WITH(dec(Rep::mat, {1, 0, 0, 0, 1, 0, 0, 0, 0}), Catch::Contains("far from orthogonal"));
  CHECK_THROWS_WITH(dec(Rep::mat, {2, 0, 0, 0, 1, 0, 0, 0, 1}), Catch::Contains("far from orthogonal"));
}

TEST_CASE("decode mat: a rounded matrix is projected, and noted beyond rounding") {
  Notes notes;
  // Rz(90) rounded to two decimals is exact; Rz(30) to two decimals is not.
  const Quat q = decode(Rep::mat, std::vector<double>{0.87, -0.5, 0, 0.5, 0.87, 0, 0, 0, 1},
                        Convention{}, notes);
  CHECK(notes.projected());
  CHECK(test::quat_gap(q, test::from_axis(Vec3(0, 0, 1), std::atan2(0.5, 0.87))) < 1e-15);
}

TEST_CASE("decode axis and rotvec, encode axis in degrees unless radians") {
  const Quat q = dec(Rep::axis, {0, 0, 2, 90});
  CHECK(test::quat_gap(q, kRz90) < test::kFewUlps);
  CHECK(test::quat_gap(dec(Rep::rotvec, {0, 0, test::kPi / 2}), kRz90) < test::kFewUlps);
  const std::vector<double> a = enc(Rep::axis, kRz90);
  CHECK(a[2] == Approx(1));
  CHECK(a[3] == Approx(90));
  Convention rad;
  rad.unit = AngleUnit::radians;
  CHECK(enc(Rep::axis, kRz90, rad)[3] == Approx(test::kPi / 2));
}

TEST_CASE("encode euler: gimbal lock is noted") {
  Notes notes;
  std::vector<double> out;
  encode(Rep::euler, dec(Rep::euler, {10, 90, 0}), Convention{}, out, notes);
  CHECK(notes.gimbal_lock);
  CHECK(out[2] == 0);
}

TEST_CASE("parse_rep and rep_name: SPEC's fixed names, and every row of the table") {
  for (const char* n : {"euler", "quat", "mat", "axis", "rotvec"}) CHECK(rep_name(*parse_rep(n)) == n);
  CHECK(!parse_rep("matrix"));
  for (const RepInfo& r : reps()) {
    CHECK(parse_rep(r.name) == r.rep);
    CHECK(&info(r.rep) == &r);
  }
  CHECK(readable_reps().size() + 1 == reps().size());
  CHECK(reps().back().rep == Rep::all);
}

TEST_CASE("value_scales: angles at a half turn, unit values at 1, a translation where encode_pose writes it") {
  using K = Scale::Kind;
  auto sizes = [](const std::vector<Scale>& s) {
    std::vector<double> out;
    for (const Scale& x : s) out.push_back(x.kind == K::fixed ? x.size : x.kind == K::vector ? -1 : 0);
    return out;
  };
  Convention c;
  CHECK(sizes(value_scales(Rep::euler, c)) == std::vector<double>{180, 180, 180});
  for (const Scale& e : value_scales(Rep::euler, c)) CHECK(e.half_open);  // written in (-180, 180]
  CHECK_FALSE(value_scales(Rep::axis, c)[3].half_open);                  // [0, 180]
  CHECK(sizes(value_scales(Rep::quat, c)) == std::vector<double>{1, 1, 1, 1});
  CHECK(sizes(value_scales(Rep::mat, c)) == std::vector<double>(9, 1));
  CHECK(sizes(value_scales(Rep::rotvec, c)) == std::vector<double>{kPi, kPi, kPi});  // radians always
  c.unit = AngleUnit::radians;
  CHECK(sizes(value_scales(Rep::axis, c)) == std::vector<double>{1, 1, 1, kPi});
  CHECK(sizes(value_scales(Rep::rotvec, c)) == std::vector<double>{kPi, kPi, kPi});
  c.pose = true;
  CHECK(sizes(value_scales(Rep::quat, c)) == std::vector<double>{-1, -1, -1, 1, 1, 1, 1});
  // [R|t] row by row: t is the 4th, 8th and 12th value; 4x3 for row vectors: the last row.
  CHECK(sizes(value_scales(Rep::mat, c)) == std::vector<double>{1, 1, 1, -1, 1, 1, 1, -1, 1, 1, 1, -1});
  c.row_vectors = true;
  CHECK(sizes(value_scales(Rep::mat, c)) == std::vector<double>{1, 1, 1, 1, 1, 1, 1, 1, 1, -1, -1, -1});
  // A copied translation (convert) is exact.
  CHECK(sizes(value_scales(Rep::euler, c, Scale{})) == std::vector<double>{0, 0, 0, kPi, kPi, kPi});

  // Every layout: the translation's scales are where encode_pose writes t.
  for (const RepInfo& row : reps()) {
    const Rep rep = row.rep;
    for (int flags = 0; flags < 32; ++flags) {
      Convention k;
      k.pose = (flags & 1) != 0;
      k.homogeneous = (flags & 2) != 0;
      k.row_vectors = (flags & 4) != 0;
      k.column_major = (flags & 8) != 0;
      k.scalar_last = (flags & 16) != 0;
      std::vector<double> v;
      Notes notes;
      encode_pose(rep, Pose{test::unit(1, 0, 0, 0), Vec3(7, 7, 7)}, k, v, notes);  // 7: only in t
      const std::vector<Scale> s = value_scales(rep, k);
      INFO(rep_name(rep) << " flags " << flags);
      REQUIRE(s.size() == v.size());
      for (std::size_t i = 0; i < v.size(); ++i) CHECK((v[i] == 7) == (s[i].kind == K::vector));
    }
  }
}
