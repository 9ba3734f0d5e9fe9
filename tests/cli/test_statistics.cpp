// mean, align, random, distance (issue 15). Expected values: scipy 1.17.1's, computed
// apart (scipy.spatial.transform.Rotation.mean and align_vectors on the inputs below) and
// stored here as numbers, so that the suite needs no scipy; closed forms by hand; and
// properties (mean of copies, signs, recovery within the noise, the angle distribution).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "support/process.hpp"

using orient::test::has;
using orient::test::numbers;
using orient::test::run_orient;
using orient::test::words;

namespace {

void same_rotation(std::vector<double> got, std::vector<double> want, double tol) {
  REQUIRE(got.size() == want.size());
  double dot = 0;
  for (std::size_t k = 0; k < got.size(); ++k) dot += got[k] * want[k];
  if (dot < 0) {
    for (double& x : want) x = -x;
  }
  for (std::size_t k = 0; k < got.size(); ++k) CHECK(std::abs(got[k] - want[k]) <= tol);
}

// Five quaternions x y z w (one of them negated) and weights.
const std::string kQuats = "0.1,0.2,0.3,0.9\n0.15,0.18,0.33,0.88\n-0.12,-0.21,-0.28,-0.91\n0.05,0.25,0.35,0.87\n0.12,0.2,0.31,0.9\n";

}  // namespace

TEST_CASE("mean: scipy's Rotation.mean, unweighted and weighted") {
  same_rotation(numbers(run_orient(words("mean --scalar-last --format csv"), kQuats).out),
                {-0.1108701214848251, -0.2134730749877347, -0.3223790614197576, -0.915537439526826}, 1e-12);
  std::string weighted = "weight,x,y,z,w\n";
  const char* w[] = {"1", "2", "0.5", "1.5", "1"};
  std::size_t at = 0;
  for (int k = 0; k < 5; ++k) {
    const std::size_t eol = kQuats.find('\n', at);
    weighted += std::string(w[k]) + "," + kQuats.substr(at, eol - at) + "\n";
    at = eol + 1;
  }
  const auto r = run_orient(words("mean --scalar-last --weights weight"), weighted);
  REQUIRE(r.status == 0);
  same_rotation(numbers(r.out.substr(r.out.find('\n') + 1)),
                {-0.11237008672142018, -0.212575708538992, -0.3318489585284884, -0.9121736679344143}, 1e-12);
  // By position in records without names: the weight last here.
  std::string last;
  at = 0;
  for (int k = 0; k < 5; ++k) {
    const std::size_t eol = kQuats.find('\n', at);
    last += kQuats.substr(at, eol - at) + "," + w[k] + "\n";
    at = eol + 1;
  }
  same_rotation(numbers(run_orient(words("mean --scalar-last --weights 5 --format csv"), last).out),
                {-0.11237008672142018, -0.212575708538992, -0.3318489585284884, -0.9121736679344143}, 1e-12);
}

TEST_CASE("mean: of copies of R is R, whatever their signs, of 30 and 90 degrees about z, 60") {
  const std::string r = "0.5 0.5 0.5 0.5\n-0.5 -0.5 -0.5 -0.5\n0.5 0.5 0.5 0.5\n";
  same_rotation(numbers(run_orient(words("mean --format text"), r).out), {0.5, 0.5, 0.5, 0.5}, 1e-15);
  const auto sixty = numbers(run_orient(words("mean --from euler 0 0 30  0 0 90")).out);
  REQUIRE(sixty.size() == 3);
  CHECK(std::abs(sixty[2] - 60) < 1e-12);
  CHECK(run_orient(words("mean --format csv"), "").status == 3);  // nothing to average
  // --pose: the translations' mean too.
  CHECK(run_orient(words("mean --pose --format text"), "1 2 3 1 0 0 0\n3 4 5 1 0 0 0\n").out == "2 3 4 1 0 0 0\n");
}

TEST_CASE("align: scipy's align_vectors on noisy vectors, and the RMS residual") {
  // b = R(10, 20, 30 xyz) a plus noise of a few thousandths.
  const std::string pairs =
      "ax,ay,az,bx,by,bz\n"
      "1,0,0,0.8147976813493736,0.4678463103929541,-0.34152014332566866\n"
      "0,1,0,-0.44096961052988237,0.8835641192593854,0.1621759111665348\n"
      "0,0,1,0.37702230636979245,0.018028311236297265,0.9274165783983233\n"
      "1,1,0,0.3738280708194912,1.3534104296523393,-0.17884423215913386\n"
      "0.3,-0.2,0.9,0.6730033022436017,-0.020333450621323326,0.6986336953274834\n";
  const auto r = run_orient(words("align --scalar-last --output-format text"), pairs);
  REQUIRE(r.status == 0);
  const auto v = numbers(r.out);
  REQUIRE(v.size() == 5);
  same_rotation({v[0], v[1], v[2], v[3]},
                {0.03788378616068115, 0.18870253142190382, 0.23886102944741466, 0.9517886225378083}, 1e-12);
  CHECK(std::abs(v[4] - 0.0012624548397725522) < 1e-12);  // scipy's rssd / sqrt(5)
  // And it is R(10, 20, 30) within the noise: a few thousandths of a radian, 0.2 degrees.
  const auto apart = numbers(run_orient(words("distance --scalar-last --to-reference " + std::to_string(v[0]) + "," +
                                              std::to_string(v[1]) + "," + std::to_string(v[2]) + "," + std::to_string(v[3]) +
                                              " --from quat --format text"),
                                        run_orient(words("euler2quat --scalar-last 10 20 30")).out).out);
  REQUIRE(apart.size() == 1);
  CHECK(apart[0] < 0.2);
  // Without noise, the rotation itself: x to y, y to -x is 90 degrees about z, residual 0.
  CHECK(numbers(run_orient(words("align --to euler 1 0 0 0 1 0  0 1 0 -1 0 0")).out) == std::vector<double>{0, 0, 90, 0});
  // One pair: not unique; the smallest rotation, with a warning.
  const auto one = run_orient(words("align --to axis 1 0 0 0 1 0"));
  CHECK(has(one.err, "not unique"));
  CHECK(numbers(one.out) == std::vector<double>{0, 0, 1, 90, 0});
}

TEST_CASE("distance: the angle between rotations, per record and from a reference") {
  CHECK(run_orient(words("distance 1 0 0 0  0.7071067811865476 0 0 0.7071067811865476")).out == "90\n");
  const auto thirty = numbers(run_orient(words("distance --from euler 0 0 10  0 0 -20")).out);
  REQUIRE(thirty.size() == 1);
  CHECK(std::abs(thirty[0] - 30) < 1e-12);
  CHECK(run_orient(words("distance --from euler --to-reference 0,0,90 --format text"), "0 0 0\n0 0 180\n").out == "90\n90\n");
  CHECK(run_orient(words("distance --radians --from euler 0 0 0  0 0 3.141592653589793")).out == "3.141592653589793\n");
}

TEST_CASE("random: reproducible, and the angles distributed as (theta - sin theta)/pi") {
  CHECK(run_orient(words("random --count 5 --seed 42")).out == run_orient(words("random --count 5 --seed 42")).out);
  CHECK(run_orient(words("random --count 5 --seed 42")).out != run_orient(words("random --count 5 --seed 43")).out);
  // chi-squared over 10 bins of equal probability of the rotation angle, 20000 rotations,
  // a fixed seed: 9 degrees of freedom, below 27.88 (p = 0.001) for a uniform sampler.
  const auto r = run_orient(words("random --count 20000 --seed 1 --to axis --radians"));
  const auto v = numbers(r.out);
  REQUIRE(v.size() == 80000);
  auto cdf = [](double t) { return (t - std::sin(t)) / 3.14159265358979323846; };
  double edges[11] = {0};
  for (int k = 1; k < 10; ++k) {  // the angles where the CDF is k/10, by bisection
    double lo = 0, hi = 3.14159265358979323846;
    for (int i = 0; i < 60; ++i) (cdf((lo + hi) / 2) < k / 10.0 ? lo : hi) = (lo + hi) / 2;
    edges[k] = lo;
  }
  edges[10] = 4;
  int bins[10] = {0};
  for (std::size_t n = 3; n < v.size(); n += 4) {
    for (int k = 0; k < 10; ++k) {
      if (v[n] >= edges[k] && v[n] < edges[k + 1]) ++bins[k];
    }
  }
  double chi2 = 0;
  for (int b : bins) chi2 += (b - 2000.0) * (b - 2000.0) / 2000.0;
  CHECK(chi2 < 27.88);
}
