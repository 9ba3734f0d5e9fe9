// check and identify through the binary: verdicts, diagnoses, tolerance edges, streams.
#include <catch2/catch.hpp>

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "support/process.hpp"

using orient::test::has;
using orient::test::numbers;
using orient::test::run_orient;
using orient::test::words;

namespace {
// R(10, 20, 30) (xyz, degrees) as a quaternion, w x y z (scipy, to 16 digits).
const std::string kQ = "0.9515485246437885 0.03813457647485015 0.18930785741199999 0.2392983377447303";
}  // namespace

TEST_CASE("check: a right answer passes with status 0 and no diagnosis") {
  const auto r = run_orient(words("check --from euler --given quat 10 20 30 " + kQ));
  CHECK(r.status == 0);
  CHECK(r.out.rfind("same rotation: 0.0000 degrees apart", 0) == 0);
  CHECK(!has(r.out, "likely mistake"));
  // Rounded to 3 decimals, it still passes by default.
  CHECK(run_orient(words("check --from euler --given quat 10 20 30  0.952 0.038 0.189 0.239")).status == 0);
}

TEST_CASE("check: each diagnosis is triggered by its wrong answer") {
  struct Case {
    std::string args, mistake;
  };
  const Case cases[] = {
      {"--from euler --given quat 10 20 30  0.9515485246437885 -0.03813457647485015 "
       "-0.18930785741199999 -0.2392983377447303",
       "inverse"},
      {"--from euler --given quat 10 20 30  0.03813457647485015 0.18930785741199999 "
       "0.2392983377447303 0.9515485246437885",
       "scalar-last (x y z w) read as scalar-first"},
      {"--from euler 10 20 30  0.17453292519943295 0.3490658503988659 0.5235987755982988",
       "radians read as degrees"},
      {"--from euler 10 20 30  30 20 10", "the angles in reverse order"},
      {"--from euler --given mat 0 0 90  0 1 0 -1 0 0 0 0 1", "transposed"},
      {"--from euler 0 90 45  45 90 0", "--order"},
  };
  for (const Case& c : cases) {
    const auto r = run_orient(words("check " + c.args));
    INFO(c.args << "\n" << r.out << r.err);
    CHECK(r.status == 1);
    CHECK(has(r.out, "different rotations"));
    CHECK(has(r.out, "likely mistake: "));
    CHECK(has(r.out, c.mistake));
  }
}

TEST_CASE("check: intrinsic and extrinsic swapped, and another sequence, are named") {
  // (10, 20, 30) meant as intrinsic XYZ, answered as the extrinsic xyz quaternion.
  const auto r = run_orient(words("check --from euler --given quat --order XYZ 10 20 30 " + kQ));
  CHECK(r.status == 1);
  CHECK(has(r.out, "in the question's values, intrinsic and extrinsic swapped: --order xyz"));
}

TEST_CASE("check: tolerance edges, in degrees") {
  CHECK(run_orient(words("check --from axis --tolerance 0.15 0 0 1 10  0 0 1 10.14")).status == 0);
  CHECK(run_orient(words("check --from axis --tolerance 0.15 0 0 1 10  0 0 1 10.16")).status == 1);
  // Without --tolerance an answer rounded to places is judged to them: 10.14 is not 10.00.
  CHECK(run_orient(words("check --from axis 0 0 1 10  0 0 1 10.14")).status == 1);
  CHECK(run_orient(words("check --from axis --tolerance 1 0 0 1 10  0 0 1 10.9")).status == 0);
  CHECK(run_orient(words("check --from axis --tolerance 1 0 0 1 10  0 0 1 11.1")).status == 1);
}

TEST_CASE("check: an answer rounded to one decimal is right to that decimal, with --tolerance, off by its rounding") {
  // XYZ (45, 45, 45) is (0.7325, 0.4619, 0.1913, 0.4619): to one decimal, 0.7 0.5 0.2 0.5.
  const auto r = run_orient(words("check --from euler --given quat --order XYZ 45 45 45  0.7 0.5 0.2 0.5"));
  CHECK(r.status == 0);
  CHECK(r.out == "right to the 1 decimal given (expected 0.7325 0.4619 0.1913 0.4619)\n");
  // Judged in degrees instead: 7 degrees off, within the 11.5 that such rounding allows.
  const auto t = run_orient(words("check --from euler --given quat --order XYZ --tolerance 0.15 45 45 45  0.7 0.5 0.2 0.5"));
  CHECK(t.status == 1);
  CHECK(has(t.out, "consistent with the rounding of the values given"));
}

TEST_CASE("check: a stream of pairs gets a result record each, status 1 if any differs") {
  const auto r = run_orient({"check", "--from", "euler", "--given", "quat"},
                            "expected_alpha,expected_beta,expected_gamma,given_w,given_x,given_y,given_z,id\n"
                            "0,0,90,0.7071067811865476,0,0,0.7071067811865476,a\n"
                            "0,0,90,0.7071067811865476,0,0,-0.7071067811865476,b\n");
  CHECK(r.status == 1);
  CHECK(r.out ==
        "degrees,same,id,mistake\n0,1,a,\n180,0,b,the inverse (conjugate) of the rotation\n");
  const auto p = run_orient({"check"}, "1 0 0 0 1 0 0 0\n");
  CHECK(p.status == 0);
  CHECK(p.out == "0 1\n");
}

TEST_CASE("identify: the lecture's airplane, and every Euler order that fits") {
  const auto r = run_orient(words(
      "identify --from mat --given quat 0.55 0.82 0.06 -0.43 0.22 0.87 0.71 -0.51 0.48  -0.46, -0.21, -0.41, 0.75"));
  CHECK(r.status == 0);
  CHECK(has(r.out, "within 1.7536 degrees (the rounding of the values given)"));
  CHECK(has(r.out, "\n--scalar-last: 1.0439 degrees apart\n"));
  const auto e = run_orient(words("identify --from mat --given euler 0.5 -0.5 0.7071067811865476 "
                                  "0.8535533905932737 0.14644660940672627 -0.5 0.1464466094067262 "
                                  "0.8535533905932737 0.5  45 45 45"));
  CHECK(has(e.out, "--order XYZ: 0.0000"));
  const auto none = run_orient(words("identify 1 0 0 0  0 0.6 0.8 0"));
  CHECK(none.status == 1);
  CHECK(has(none.out, "no interpretation reproduces the answer"));
  CHECK(has(none.out, "closest: "));
}

TEST_CASE("check and identify: usage and invalid values") {
  CHECK(run_orient(words("check 1 0 0 0")).status == 2);
  CHECK(run_orient(words("identify")).status == 2);
  CHECK(run_orient(words("check 0 0 0 0  1 0 0 0")).status == 3);
}

TEST_CASE("identify: a transposed matrix is named once, as --row-vectors (or --column-major)") {
  // Rz(90) listed column by column against its quaternion: one reading, one line.
  const auto r = run_orient(words("identify --from mat --given quat 0 1 0 -1 0 0 0 0 1  0.7071 0 0 0.7071"));
  CHECK(r.status == 0);
  CHECK(has(r.out, "--row-vectors (or --column-major): 0.0000 degrees apart\n"));
  CHECK_FALSE(has(r.out, "\n--column-major:"));
}

TEST_CASE("values as students type them: -pi/2 is a value, a decimal comma is named") {
  CHECK(run_orient(words("euler2quat 0 -pi/2 0")).out == "0.7071067811865476 0 -0.7071067811865476 0\n");
  const auto comma = run_orient(words("euler2quat 0,5 0 0"));
  CHECK(comma.status == 2);
  CHECK(has(comma.err, "found 4 values; is 0,5 one value with a decimal comma? orient reads a comma as a separator: write 0.5"));
  // check: digits after the point still set the rounding, whatever the brackets.
  CHECK(run_orient({"check", "--from", "euler", "--given", "quat", "45 45 45", "[0.845, 0.191, 0.462, 0.191]"}).status == 0);
}

namespace {
// The words of `text` that are numbers, in order.
std::vector<double> only_numbers(std::string text) {
  for (char& c : text) {
    if (c == '[' || c == ']' || c == ',' || c == '(' || c == ')' || c == '=') c = ' ';
  }
  std::vector<double> out;
  std::size_t at = 0;
  while (at < text.size()) {
    while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at])) != 0) ++at;
    std::size_t end = at;
    while (end < text.size() && std::isspace(static_cast<unsigned char>(text[end])) == 0) ++end;
    const std::string word = text.substr(at, end - at);
    char* stop = nullptr;
    const double v = std::strtod(word.c_str(), &stop);
    if (!word.empty() && stop == word.c_str() + word.size()) out.push_back(v);
    at = end;
  }
  return out;
}
// The numbers of the line of `text` that starts with `start`.
std::vector<double> numbers_of_line(const std::string& text, const std::string& start) {
  const std::size_t at = text.find(start);
  if (at == std::string::npos) return {};
  std::string line = text.substr(at + start.size(), text.find('\n', at) - at - start.size());
  for (char& c : line) {
    if (c == '[' || c == ']' || c == ',' || c == '(' || c == ')' || c == '=') c = ' ';
  }
  return only_numbers(line);
}
void near6(const std::vector<double>& got, const std::vector<double>& want) {  // 6 decimals shown
  REQUIRE(got.size() == want.size());
  for (std::size_t k = 0; k < got.size(); ++k) CHECK(std::abs(got[k] - want[k]) <= 5e-7);
}
}  // namespace

TEST_CASE("explain euler2mat: the factors and their product, each evaluated again here") {
  const auto r = run_orient(words("explain euler2mat 30 45 60"));
  REQUIRE(r.status == 0);
  CHECK(r.out.rfind("Euler angles, --order xyz: R = Rz(60) Ry(45) Rx(30) (extrinsic", 0) == 0);
  const double d = 3.14159265358979323846 / 180, c30 = std::cos(30 * d), s30 = std::sin(30 * d),
               c45 = std::cos(45 * d), s45 = std::sin(45 * d), c60 = std::cos(60 * d), s60 = std::sin(60 * d);
  // Rz(60) rows, Ry Rx, and R = Rz Ry Rx multiplied out by hand.
  near6(numbers_of_line(r.out, "  Rz(60): cos"), {c60, s60});
  const std::vector<double> ryrx = {c45, s45 * s30, s45 * c30, 0, c30, -s30, -s45, c45 * s30, c45 * c30};
  const std::size_t at = r.out.find("Ry Rx =\n");
  REQUIRE(at != std::string::npos);
  const std::string after = r.out.substr(at + 8);
  near6(only_numbers(after.substr(0, after.find("R = "))), ryrx);
  const std::vector<double> R = {c60 * c45, c60 * s45 * s30 - s60 * c30, c60 * s45 * c30 + s60 * s30,
                                 s60 * c45, s60 * s45 * s30 + c60 * c30, s60 * s45 * c30 - c60 * s30,
                                 -s45,      c45 * s30,                   c45 * c30};
  near6(numbers_of_line(r.out, "mat ="), R);
  const std::string product = after.substr(after.find("R = Rz (Ry Rx) =\n") + 18);
  near6(only_numbers(product.substr(0, product.find("mat ="))), R);
}

TEST_CASE("explain mat2euler: the textbook extraction, each formula evaluated again here") {
  // Rz(60) Ry(45) Rx(30) from the test above, entries to 6 decimals.
  const auto r = run_orient(words("explain mat2euler 0.353553 -0.573223 0.739199 0.612372 0.739199 0.28033 -0.707107 0.353553 0.612372"));
  REQUIRE(r.status == 0);
  const double deg = 180 / 3.14159265358979323846;
  // b = asin(-r31), a = atan2(r32, r33), c = atan2(r21, r11), evaluated on the entries given.
  near6(numbers_of_line(r.out, "  b = asin(-r31) "), {0.707107, std::asin(0.707107) * deg});
  near6(numbers_of_line(r.out, "  a = atan2(r32, r33) "), {0.353553, 0.612372, std::atan2(0.353553, 0.612372) * deg});
  near6(numbers_of_line(r.out, "  c = atan2(r21, r11) "), {0.612372, 0.353553, std::atan2(0.612372, 0.353553) * deg});
  // And both routes agree with the angles put in, to the rounding of the entries.
  const std::vector<double> e = numbers_of_line(r.out, "euler =");
  REQUIRE(e.size() == 3);
  CHECK(std::abs(e[0] - 30) < 1e-3);
  CHECK(std::abs(e[1] - 45) < 1e-3);
  CHECK(std::abs(e[2] - 60) < 1e-3);
}

TEST_CASE("explain interp: slerp's dot product, Omega and weights, evaluated again here") {
  // From the identity to 90 degrees about z given as its negative: the sign is flipped,
  // Omega = 45 degrees, and at t = 1/4 the weights are sin(33.75)/sin(45), sin(11.25)/sin(45).
  const auto r = run_orient(words("explain interp --at 0.25 1 0 0 0  -0.7071067811865476 0 0 -0.7071067811865476"));
  REQUIRE(r.status == 0);
  CHECK(has(r.out, "q1.q2 < 0: q2 and -q2 are the same rotation"));
  const double d = 3.14159265358979323846 / 180;
  near6(numbers_of_line(r.out, "Omega = acos(q1.q2) "), {45});
  near6(numbers_of_line(r.out, "  weights "), {std::sin(33.75 * d) / std::sin(45 * d), std::sin(11.25 * d) / std::sin(45 * d)});
  near6(numbers_of_line(r.out, "quat ="), {std::cos(11.25 * d), 0, 0, std::sin(11.25 * d)});
}

TEST_CASE("explain check: both as quaternions, the angle 2 acos|<q1, q2>|, then check's verdict") {
  const auto r = run_orient(words("explain check --from euler --given quat 45 45 45  0.845 0.191 0.462 0.191"));
  CHECK(r.status == 0);
  // q1 of R(45, 45, 45) = qz(45) qy(45) qx(45), closed form: c = cos 22.5, s = sin 22.5.
  const double c = std::cos(3.14159265358979323846 / 8), s = std::sin(3.14159265358979323846 / 8);
  const double q1[4] = {c * c * c + s * s * s, c * c * s - s * s * c, c * s * c + s * c * s, s * c * c - c * s * s};
  near6(numbers_of_line(r.out, "as a quaternion: q1 "), {q1[0], q1[1], q1[2], q1[3]});
  const double n2 = std::sqrt(0.845 * 0.845 + 0.191 * 0.191 + 0.462 * 0.462 + 0.191 * 0.191);
  const double q2[4] = {0.845 / n2, 0.191 / n2, 0.462 / n2, 0.191 / n2};
  double dot = 0;
  for (int k = 0; k < 4; ++k) dot += q1[k] * q2[k];
  const std::vector<double> angle = numbers_of_line(r.out, "angle = 2 acos |<q1, q2>| ");
  REQUIRE(angle.size() == 1);
  CHECK(std::abs(angle[0] - 2 * std::acos(dot) * 180 / 3.14159265358979323846) < 1e-4);  // acos near 1: 1e-4 degrees
  CHECK(has(r.out, "the verdict:\nright to the 3 decimals given (expected 0.8446 0.1913 0.4619 0.1913)\n"));
}
