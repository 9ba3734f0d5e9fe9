// Times as robots and animators write them: exact from input to output. Every written time
// of each grid is compared with the grid computed here, in integers or as the double
// nearest a fraction (a correctly rounded division of two exact doubles).
#include <catch2/catch.hpp>

#include <charconv>
#include <cstdint>
#include <string>
#include <vector>

#include "support/process.hpp"

using orient::test::has;
using orient::test::Result;
using orient::test::run_orient;
using orient::test::words;
using orient::test::numbers;

namespace {

// The first field of every output line (CSV or text).
std::vector<std::string> times(const std::string& out) {
  std::vector<std::string> t;
  std::size_t at = 0;
  while (at < out.size()) {
    const std::size_t end = out.find('\n', at);
    const std::string line = out.substr(at, end - at);
    t.push_back(line.substr(0, line.find(line.find(',') != std::string::npos ? ',' : ' ')));
    at = end + 1;
  }
  return t;
}

std::string shortest(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// "1.396" + k/4 written as a decimal, by integers: thousandths 1396 + 250 k.
std::string thousandths(std::int64_t v) {
  std::string s = std::to_string(v / 1000);
  std::string frac = std::to_string(v % 1000);
  frac.insert(0, 3 - frac.size(), '0');
  while (!frac.empty() && frac.back() == '0') frac.pop_back();
  return frac.empty() ? s : s + "." + frac;
}

const std::string kTwoKeys = "0 1 0 0 0\n1 0 0 0 1\n";

}  // namespace

TEST_CASE("times: nanosecond stamps resample at 100 Hz on the exact integer grid") {
  // EuRoC-style: 1403636579758555392 ns, then a second later. 100 Hz: every 10^7 ns.
  const std::int64_t t0 = 1403636579758555392;
  const std::string in = "#timestamp [ns],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z []\n" + std::to_string(t0) +
                         ",1,0,0,0\n" + std::to_string(t0 + 1000000000) + ",0,0,0,1\n";
  const Result r = run_orient(words("interp --time-unit ns --fps 100"), in);
  REQUIRE(r.status == 0);
  const std::vector<std::string> t = times(r.out);
  REQUIRE(t.size() == 102);  // the header, then 101 samples
  CHECK(t[0] == "#timestamp [ns]");  // (a comment still: evo skips it, and reads the line without as numbers)
  for (int k = 0; k <= 100; ++k) CHECK(t[static_cast<std::size_t>(k + 1)] == std::to_string(t0 + 10000000LL * k));
  // The header says [ns]: the same grid without --time-unit; and in the field's own
  // numbers when --time-unit s says they are seconds.
  CHECK(times(run_orient(words("interp --fps 100"), in).out) == t);
  CHECK(times(run_orient(words("interp --dt 10ms"), in).out) == t);
  CHECK(times(run_orient(words("interp --time-unit s --dt 10000000"), in).out) == t);
  CHECK(times(run_orient(words("interp --time-unit ns --dt 10ms"), in).out) == t);
  // Halfway in time, halfway in angle (90 about z): slerp on the exact difference.
  CHECK(has(r.out, std::to_string(t0 + 500000000) + ",0.7071067811865476,0,0,0.7071067811865475\n"));
}

TEST_CASE("times: nine-decimal epoch seconds are written with their nine decimals, keyframes byte for byte") {
  const std::string in = "t,w,x,y,z\n1700000000.123456789,1,0,0,0\n1700000001.123456789,0,0,0,1\n";
  const Result r = run_orient(words("interp --dt 0.25"), in);
  CHECK(times(r.out) == std::vector<std::string>{"t", "1700000000.123456789", "1700000000.373456789", "1700000000.623456789",
                                                 "1700000000.873456789", "1700000001.123456789"});
  CHECK(times(run_orient(words("interp --at 1700000000.123456789,1700000000.1234567891"), in).out) ==
        std::vector<std::string>{"t", "1700000000.123456789", "1700000000.1234567891"});
  // A keyframe written 1.50 stays 1.50 where it is written.
  CHECK(times(run_orient(words("interp --dt 0.5"), "1.50 1 0 0 0\n2.50 0 0 0 1\n").out) ==
        std::vector<std::string>{"1.50", "2", "2.50"});
}

TEST_CASE("times: --dt 0.25 samples t0 + k/4 and nothing else") {
  const std::string in = "1.396 1 0 0 0\n13.864 0 0 0 1\n";
  const std::vector<std::string> t = times(run_orient(words("interp --dt 0.25"), in).out);
  REQUIRE(t.size() == 50);  // 1.396 + 49/4 = 13.646; 13.896 is past the last keyframe
  for (int k = 0; k < 50; ++k) CHECK(t[static_cast<std::size_t>(k)] == thousandths(1396 + 250 * k));
}

TEST_CASE("times: --dt 0.1, --dt 1/30, --fps 30000/1001 and --dt 0.0333333, every written time") {
  std::vector<std::string> tenths, thirtieths, ntsc, rounded;
  for (int k = 0; k <= 10; ++k) tenths.push_back(k == 0 ? "0" : k == 10 ? "1" : std::string("0.").append(std::to_string(k)));
  for (int k = 0; k <= 30; ++k) thirtieths.push_back(shortest(k / 30.0));
  for (int k = 0; k * 1001 <= 30000; ++k) ntsc.push_back(shortest(k * 1001 / 30000.0));
  for (int k = 0; k < 30; ++k) {  // k * 0.0333333 exactly: 333333 k ten-millionths
    std::string d = std::to_string(333333 * k);
    d.insert(0, 8 - std::min<std::size_t>(8, d.size()), '0');
    d.insert(d.begin() + 1, '.');  // (not insert(1, "."): GCC 12's -Wrestrict misfires)
    while (d.back() == '0') d.pop_back();
    if (d.back() == '.') d.pop_back();
    rounded.push_back(d);
  }
  rounded.push_back("1");  // the keyframe, on the 1/30 grid, in place of 0.999999
  CHECK(times(run_orient(words("interp --dt 0.1"), kTwoKeys).out) == tenths);
  CHECK(times(run_orient(words("interp --dt 1/30"), kTwoKeys).out) == thirtieths);
  CHECK(times(run_orient(words("interp --fps 30"), kTwoKeys).out) == thirtieths);
  CHECK(times(run_orient(words("interp --fps 30000/1001"), kTwoKeys).out) == ntsc);
  const Result r = run_orient(words("interp --dt 0.0333333"), kTwoKeys);
  CHECK(times(r.out) == rounded);
  CHECK(has(r.err, "--dt 0.0333333 is 1/30 rounded"));
}

TEST_CASE("times: frame numbers at 24 fps, resampled at 12: frames 1, 3, 5, and units on the options") {
  std::string in = "frame,w,x,y,z\n";
  for (int f = 1; f <= 9; ++f) in += std::to_string(f) + (f % 2 == 1 ? ",1,0,0,0\n" : ",0,0,0,1\n");
  CHECK(times(run_orient(words("interp --time-unit frames --fps 24 --to-fps 12"), in).out) ==
        std::vector<std::string>{"frame", "1", "3", "5", "7", "9"});
  // Every frame by default; --dt in frames; --dt with a unit in seconds (1/12 s: 2 frames).
  CHECK(times(run_orient(words("interp --time-unit frames --fps 24"), in).out).size() == 10);
  CHECK(times(run_orient(words("interp --time-unit frames --fps 24 --dt 4"), in).out) ==
        std::vector<std::string>{"frame", "1", "5", "9"});
  CHECK(times(run_orient(words("interp --time-unit frames --fps 24 --dt 1/12s"), in).out) ==
        std::vector<std::string>{"frame", "1", "3", "5", "7", "9"});
  // Milliseconds in the field, the grid in seconds: 0.25 s is 250 ms.
  CHECK(times(run_orient(words("interp --time-unit ms --dt 0.25"), "0 1 0 0 0\n1000 0 0 0 1\n").out) ==
        std::vector<std::string>{"0", "250", "500", "750", "1000"});
  // Frames sampled in frames need no rate; a time in seconds does.
  CHECK(times(run_orient(words("interp --time-unit frames --dt 2"), in).out) ==
        std::vector<std::string>{"frame", "1", "3", "5", "7", "9"});
  CHECK(run_orient(words("interp --time-unit frames --dt 1/12s"), in).status == 2);  // (no rate)
  CHECK(run_orient(words("interp --time-unit s --to-fps 12 --dt 1"), in).status == 2);  // (no frames)
  // The field named frame counts frames without --time-unit: every second frame, and
  // --to-fps at half the rate.
  CHECK(times(run_orient(words("interp --dt 2"), in).out) == std::vector<std::string>{"frame", "1", "3", "5", "7", "9"});
  CHECK(times(run_orient(words("interp --fps 24 --to-fps 12"), in).out) ==
        std::vector<std::string>{"frame", "1", "3", "5", "7", "9"});
  CHECK(run_orient(words("interp --to-fps 12"), in).status == 2);  // (no rate)
  CHECK(run_orient(words("interp --time-unit hours --dt 1"), in).status == 2);
}

TEST_CASE("times: the unit the time field's name says, unless --time-unit says otherwise") {
  // pi/2000 rad about z in 1 ms: 90 degrees a second.
  const std::string q = ",0.9999996915748783,0,0,0.0007853980826519387\n";
  const std::string euroc = "#timestamp [ns],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z []\n1403636579758555392,1,0,0,0\n"
                            "1403636579759555392" + q;
  auto wz = [](const Result& r) { return numbers(r.out.substr(r.out.rfind('\n', r.out.size() - 2) + 1)).back(); };
  const Result ns = run_orient(words("delta --to angular-velocity"), euroc);
  REQUIRE(ns.status == 0);
  CHECK(std::abs(wz(ns) - 90) < 1e-9);
  CHECK(std::abs(wz(run_orient(words("delta --to angular-velocity"), "t_ms,w,x,y,z\n0,1,0,0,0\n1" + q)) - 90) < 1e-9);
  CHECK(std::abs(wz(run_orient(words("delta --to angular-velocity"), "time (us),w,x,y,z\n0,1,0,0,0\n1000" + q)) - 90) < 1e-9);
  CHECK(std::abs(wz(run_orient(words("delta --to angular-velocity"), "t[s],w,x,y,z\n0,1,0,0,0\n0.001" + q)) - 90) < 1e-9);
  // --time-unit overrides the name: the stamps read as seconds, 1e-3 s read as 1e6 s apart.
  CHECK(std::abs(wz(run_orient(words("delta --to angular-velocity --time-unit s"), euroc)) - 90e-9) < 1e-15);
  // JSON keys alike; a frame number is no time for delta.
  CHECK(std::abs(wz(run_orient(words("delta --to angular-velocity --output-format csv"),
                               "{\"timestamp_ns\":0,\"w\":1,\"x\":0,\"y\":0,\"z\":0}\n"
                               "{\"timestamp_ns\":1000000,\"w\":0.9999996915748783,\"x\":0,\"y\":0,\"z\":0.0007853980826519387}\n")) -
                 90) < 1e-9);
  CHECK(run_orient(words("delta --to angular-velocity"), "frame,w,x,y,z\n1,1,0,0,0\n2,1,0,0,0\n").status == 3);
  // EuRoC's ground truth names its stamps #timestamp: 19 digits are no seconds (4e11 years).
  const std::string gt = "#timestamp,q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z []\n1403636579758555392,1,0,0,0\n"
                         "1403636579759555392" + q;
  const Result inferred = run_orient(words("delta --to angular-velocity"), gt);
  CHECK(std::abs(wz(inferred) - 90) < 1e-9);
  CHECK(inferred.err.find("read as nanoseconds") != std::string::npos);
  CHECK(std::abs(wz(run_orient(words("delta --to angular-velocity --time-unit s"), gt)) - 90e-9) < 1e-15);
}

TEST_CASE("times: --start, --end and --at are points of the file's clock, --dt and --fps durations") {
  const std::int64_t t0 = 1403636579758555392;
  const std::string in = "#timestamp [ns],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z []\n" + std::to_string(t0) +
                         ",1,0,0,0\n" + std::to_string(t0 + 1000000000) + ",0,0,0,1\n";
  // From half a second in, at 4 Hz: t0 + 0.5 s and t0 + 0.75 s, then the last keyframe.
  const Result r = run_orient(words("interp --fps 4 --start " + std::to_string(t0 + 500000000)), in);
  CHECK(times(r.out) == std::vector<std::string>{"#timestamp [ns]", std::to_string(t0 + 500000000),
                                                 std::to_string(t0 + 750000000), std::to_string(t0 + 1000000000)});
  CHECK(times(run_orient(words("interp --at " + std::to_string(t0 + 250000000)), in).out) ==
        std::vector<std::string>{"#timestamp [ns]", std::to_string(t0 + 250000000)});
  // A keyframe whose time field's name says another unit than the first's: refused.
  const Result mixed = run_orient(words("interp --dt 1"), "{\"t_ms\":0,\"w\":1,\"x\":0,\"y\":0,\"z\":0}\n"
                                                         "{\"t_s\":1,\"w\":1,\"x\":0,\"y\":0,\"z\":0}\n");
  CHECK(mixed.status == 3);
  CHECK(mixed.err.find("first keyframe's said ms") != std::string::npos);
}
