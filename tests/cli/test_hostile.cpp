// The features of the last rounds under hostile input (issue 21): each case failed before
// its fix. Expected values by hand or computed here from the inputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"

using orient::test::has;
using orient::test::numbers;
using orient::test::Result;
using orient::test::run_orient;
using orient::test::run_shell;
using orient::test::words;

namespace {

std::string scratch(const std::string& name, const std::string& content) {
  const char* tmp = std::getenv("TMPDIR");
  const std::string path = std::string(tmp != nullptr ? tmp : "/tmp") + "/orient-hostile-" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

}  // namespace

TEST_CASE("hostile: a line over 1 MiB in a regular file is skipped with --keep-going, the records around it kept") {
  // A regular file is read in whole buffers, so the bytes after the long line's newline
  // arrive with it (a pipe gives 64 KiB at a time, which hid this).
  const std::string long_line(3 << 20, '7');
  for (const std::string& f : {std::string("text"), std::string("csv"), std::string("jsonl")}) {
    const std::string a = f == "jsonl" ? "[1,0,0,0]" : f == "csv" ? "1,0,0,0" : "1 0 0 0";
    const std::string b = f == "jsonl" ? "[0,0,0,1]" : f == "csv" ? "0,0,0,1" : "0 0 0 1";
    const std::string file = scratch("long." + f, a + "\n" + long_line + "\n" + b + "\n");
    INFO(f);
    const Result r = run_orient({"quat2euler", "--keep-going", "--format", f, "--input", file});
    CHECK(r.status == 3);
    CHECK(has(r.err, file + ":2:1: line longer than 1048576 bytes: skipped"));
    const std::string e1 = f == "jsonl" ? "[0,0,0]" : f == "csv" ? "0,0,0" : "0 0 0";
    const std::string e2 = f == "jsonl" ? "[0,0,180]" : f == "csv" ? "0,0,180" : "0 0 180";
    CHECK(r.out == e1 + "\n" + e2 + "\n");
    // Without --keep-going: the record before it written, then the error.
    const Result stop = run_orient({"quat2euler", "--format", f, "--input", file});
    CHECK(stop.status == 3);
    CHECK(stop.out == e1 + "\n");
    std::remove(file.c_str());
  }
}

TEST_CASE("hostile: align's residual is that of b - R a: the rounding for exact pairs, the noise for noisy ones") {
  // b = R a for R = 0.7 rad about z, a random; then with N(0, 1e-9) noise. The residual
  // expected is computed here from the pairs and the rotation orient writes.
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-10, 10);
  std::normal_distribution<double> noise(0, 1e-9);
  const double c = std::cos(0.7), s = std::sin(0.7);
  for (const double sigma : {0.0, 1e-9}) {
    std::vector<std::vector<double>> pairs;
    std::string text;
    for (int k = 0; k < 200; ++k) {
      const double ax = u(gen), ay = u(gen), az = u(gen);
      std::vector<double> p = {ax, ay, az, c * ax - s * ay, s * ax + c * ay, az};
      if (sigma > 0) {
        for (int j = 3; j < 6; ++j) p[static_cast<std::size_t>(j)] += noise(gen);
      }
      char line[256];
      std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", p[0], p[1], p[2], p[3], p[4], p[5]);
      text += line;
      pairs.push_back(p);
    }
    const std::vector<double> out = numbers(run_orient(words("align --exact"), text).out);
    REQUIRE(out.size() == 5);
    const double w = out[0], x = out[1], y = out[2], z = out[3];
    const double m[3][3] = {{1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * w * z, 2 * x * z + 2 * w * y},
                            {2 * x * y + 2 * w * z, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * w * x},
                            {2 * x * z - 2 * w * y, 2 * y * z + 2 * w * x, 1 - 2 * x * x - 2 * y * y}};
    double sum = 0;
    for (const auto& p : pairs) {
      for (int i = 0; i < 3; ++i) {
        const double d = p[static_cast<std::size_t>(3 + i)] - (m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2]);
        sum += d * d;
      }
    }
    const double direct = std::sqrt(sum / 200);
    INFO("sigma " << sigma << ": orient " << out[4] << ", from b - R a " << direct);
    if (sigma == 0) {
      CHECK(out[4] < 1e-14);  // (the rounding of R's entries and of b; it was 3.8e-8)
      CHECK(std::abs(out[4] - direct) < 2e-15);
    } else {
      CHECK(std::abs(out[4] - direct) < 1e-6 * direct);  // (it was 0)
      CHECK(out[4] > 1e-9);
    }
  }
}

TEST_CASE("hostile: a failed write is status 4 with a message, for every command and for help") {
  for (const std::string& args : {std::string("check 1 0 0 0 1 0 0 0"), std::string("identify 1 0 0 0 1 0 0 0"),
                                  std::string("explain euler2quat 0 0 90"), std::string("help"), std::string("--help"),
                                  std::string("--version"), std::string("completions bash"), std::string("presets"),
                                  std::string("euler2quat --help"), std::string("euler2quat 0 0 90")}) {
    INFO(args);
    const Result r = run_shell("\"$ORIENT\" " + args + " > /dev/full");
    CHECK(r.status == 4);
    CHECK(has(r.err, "orient: cannot write output: No space left on device"));
  }
}

TEST_CASE("hostile: mean writes no mean of the records before an invalid one, with --keep-going, of the good ones") {
  // The identity, a zero quaternion, 90 degrees about z: the mean of the two good ones is
  // 45 degrees about z (equal weights, by the symmetry of the two).
  const std::string in = "1,0,0,0\n0,0,0,0\n0.7071067811865476,0,0,0.7071067811865476\n";
  const Result stop = run_orient(words("mean --to euler"), in);
  CHECK(stop.status == 3);
  CHECK(stop.out.empty());
  const Result go = run_orient(words("mean --to euler --keep-going"), in);
  CHECK(go.status == 3);
  CHECK(go.out == "0,0,45\n");
  // align: the same.
  const Result align = run_orient(words("align"), "1,0,0,0,1,0\n0,0,0,1,0,0\n0,1,0,-1,0,0\n");
  CHECK(align.status == 3);
  CHECK(align.out.empty());
}

TEST_CASE("hostile: weights near the largest double are weights, not a zero quaternion") {
  const Result r = run_orient(words("mean --weights weight --to euler"),
                              "weight,qw,qx,qy,qz\n1e308,1,0,0,0\n1e308,0.7071067811865476,0,0,0.7071067811865476\n");
  CHECK(r.status == 0);
  CHECK(r.out == "alpha,beta,gamma\n0,0,45\n");
  // A pose's translations too: the mean of (0, 0, 0) and (2, 4, 6) is (1, 2, 3).
  CHECK(run_orient(words("mean --pose --weights weight --to euler"),
                   "weight,tx,ty,tz,qw,qx,qy,qz\n1.7e308,0,0,0,1,0,0,0\n1.7e308,2,4,6,1,0,0,0\n")
            .out == "tx,ty,tz,alpha,beta,gamma\n1,2,3,0,0,0\n");
}

TEST_CASE("hostile: a --columns range of a billion fields is refused at once") {
  const Result r = run_orient(words("quat2euler --columns 1-1000000000"), "1,0,0,0\n");
  CHECK(r.status == 2);
  CHECK(has(r.err, "'1-1000000000' names 1000000000 fields; a group holds at most 4096"));
}

TEST_CASE("hostile: random's --seed and --count are whole numbers that fit, or usage errors") {
  for (const std::string& bad : {std::string("--seed -1"), std::string("--seed 18446744073709551616"),
                                 std::string("--count 1e20"), std::string("--count -3"), std::string("--seed 1.5")}) {
    INFO(bad);
    const Result r = run_orient(words("random " + bad));
    CHECK(r.status == 2);
    CHECK(has(r.err, "give a whole number from 0 to 18446744073709551615"));
  }
  CHECK(run_orient(words("random --seed 18446744073709551615")).status == 0);
}

TEST_CASE("hostile: what an exact operation computes is written as given, not cleaned at a larger scale") {
  // The identity and a quarter turn copy and permute: 1.00001 next to 1e10 stays 1.00001.
  CHECK(run_orient(words("rotate 1 0 0 0 1e10 1.00001 0")).out == "1e+10 1.00001 0\n");
  CHECK(run_orient(words("rotate 0.7071067811865476 0 0 0.7071067811865476 1e10 1.00001 0")).out == "-1.00001 1e+10 0\n");
  CHECK(run_orient(words("compose --pose 0 0 0 1 0 0 0  1e10 1.00001 0 1 0 0 0")).out == "1e+10 1.00001 0 1 0 0 0\n");
  CHECK(run_orient(words("inverse --pose 1e10 1.00001 0 1 0 0 0")).out == "-1e+10 -1.00001 0 1 0 0 0\n");
  // A copy is a copy, even of a value near a short decimal.
  CHECK(run_orient(words("rotate 1 0 0 0 1.0000000000000002 0 0")).out == "1.0000000000000002 0 0\n");
  // Arithmetic noise is still removed, at the component's own scale: 30 degrees about z
  // takes (2, 0, 0) to (2 cos 30, 1, 0), and sin 30 = 0.5 is 0.49999999999999994 in doubles.
  const std::vector<double> p = numbers(run_orient(words("rotate --from euler 0 0 30 2 0 0")).out);
  REQUIRE(p.size() == 3);
  CHECK(std::abs(p[0] - std::sqrt(3.0)) < 1e-15);
  CHECK(p[1] == 1);
  CHECK(p[2] == 0);
}

TEST_CASE("hostile: quaternions near the largest double are normalised, not turned into NaN") {
  CHECK(run_orient(words("quat2mat 1.7976931348623157e308 0 0 1.7976931348623157e308")).out == "0 -1 0 1 0 0 0 0 1\n");
  CHECK(run_orient(words("axis2quat 1.7e308 1.7e308 0 90")).out == "0.7071067811865476 0.5 0.5 0\n");
  const Result v = run_orient(words("rotvec2quat 1.7e308 1.7e308 0"));
  CHECK(v.status == 3);
  CHECK(has(v.err, "a rotation vector whose angle |r| is beyond the range of a double"));
}

TEST_CASE("hostile: hints lead the right way: --pose for a KITTI line, a zero vector named as one") {
  const Result kitti = run_orient(words("mat2quat 0 -1 0 10.5 1 0 0 -2.25 0 0 1 3"));
  CHECK(kitti.status == 2);
  CHECK(has(kitti.err, "12 values are a pose (a rotation and a translation): give --pose"));
  CHECK(has(run_orient(words("mat2quat"), "0,-1,0,10.5,1,0,0,-2.25,0,0,1,3\n").err, "give --pose"));
  const Result zero = run_orient(words("align 0 0 0 1 0 0"));
  CHECK(zero.status == 3);
  CHECK(has(zero.err, "a is the zero vector: it has no direction to align"));
}

TEST_CASE("hostile: messages name the real cause") {
  CHECK(has(run_orient(words("euler2quat 1e400 0 0")).err, "too large for a double: \"1e400\""));
  CHECK(has(run_orient(words("interp --steps 0"), "0 1 0 0 0\n1 0 0 0 1\n").err, "--steps 0: give 1 or more steps per segment"));
  CHECK(has(run_orient(words("interp --at 0.5 --lerp nope"), "t,w,x,y,z\n0,1,0,0,0\n1,0,0,0,1\n").err,
            "--lerp nope: the records have no such field; found t,w,x,y,z"));
  CHECK(has(run_orient({"quat2euler", "--delimiter", ";"}, "w,x,y,z\n1,0,0,0\n").err,
            "the header is one field with the delimiter ;, and holds ',': is that the delimiter (--delimiter ,)?"));
  CHECK(has(run_orient(words("interp --dt 1e-300"), "0 1 0 0 0\n1 0 0 0 1\n").err,
            "--dt 1e-300: times are exact: give a decimal of at most 18 digits without an exponent, or a fraction p/q"));
  CHECK(has(run_orient({"euler2quat", "45 \xC2\xB0x", "0", "0"}).err, "not a number: \"\xC2\xB0x\""));  // (shown as typed)
}

TEST_CASE("hostile: no lenient reading: ragged rows, a unit twice") {
  const Result ragged = run_orient(words("mat2quat"), "{\"mat\":[[0,-1],[0,1,0,0],[0,0,1]]}\n");
  CHECK(ragged.status == 3);
  CHECK(has(ragged.err, "expected a row of the length of the rows before it"));
  CHECK(run_orient(words("mat2quat"), "[[0,-1],[0,1,0,0],[0,0,1]]\n").status == 3);
  const Result twice = run_orient({"euler2quat", "45\xC2\xB0\xC2\xB0", "0", "0"});
  CHECK(twice.status == 3);
  CHECK(has(twice.err, "not a number"));
}

TEST_CASE("hostile: a time or weight that is one of the rotation's fields is a usage error") {
  const Result t = run_orient(words("interp --at 0 --time-column w"), "t,w,x,y,z\n0,1,0,0,0\n");
  CHECK(t.status == 2);
  CHECK(has(t.err, "--time-column w: w is a field of the rotation (w x y z)"));
  const Result w = run_orient(words("mean --weights qw"), "qw,qx,qy,qz\n1,0,0,0\n");
  CHECK(w.status == 2);
  CHECK(has(w.err, "--weights qw: qw is a field of the rotation"));
}

TEST_CASE("hostile: JSON numbers read as RFC 8259 writes them, whatever else is refused at its column") {
  // The scan that finds a number's end checks its grammar too (issue 25): the same
  // numbers as before, the same refusals. Expected angles by hand: q = (0, 1, 0, 0) is a
  // half turn about x.
  for (const char* good : {"[0,1,0,0]", "[-0,1,0,0]", "[0,1E+0,0,0]", "[0e0,10e-1,0.0,-0]", "[1e-400,1,0,0]"}) {
    INFO(good);
    const Result r = run_orient(words("quat2euler"), std::string(good) + "\n");
    CHECK(r.status == 0);
    CHECK(r.out == "[180,0,0]\n");
  }
  for (const char* bad : {"[1.2.3,0,0,0]", "[01,0,0,0]", "[1.,0,0,0]", "[-,0,0,0]", "[+1,0,0,0]", "[.5,0,0,0]"}) {
    INFO(bad);
    const Result r = run_orient(words("quat2euler --keep-going"), std::string(bad) + "\n[0,1,0,0]\n");
    CHECK(r.status == 3);
    CHECK(r.out == "[180,0,0]\n");  // the record after it kept
    CHECK(has(r.err, "stdin:1:2: expected a number, found \"" + std::string(bad + 1) + "\""));
  }
  const Result tail = run_orient(words("quat2euler"), "[1,0,0,0e]\n");
  CHECK(tail.status == 3);
  CHECK(has(tail.err, "stdin:1:8: expected a number, found \"0e]\""));
  const Result huge = run_orient(words("quat2euler"), "[1e400,0,0,0]\n");
  CHECK(huge.status == 3);
  CHECK(has(huge.err, "stdin:1:2: a number beyond the range of a double: \"1e400\""));
}
