// The binary end to end: help and its examples, every conversion pair, the convention
// flags, and streams of text records.
#include <catch2/catch.hpp>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <map>
#include <sstream>

#include "support/process.hpp"

using orient::test::numbers;
using orient::test::run_orient;
using orient::test::run_shell;
using orient::test::words;

namespace {

const std::vector<std::string> kCommands = {
    "convert",    "euler2quat",  "euler2mat",   "euler2axis", "euler2rotvec", "quat2euler",  "quat2mat",
    "quat2axis",  "quat2rotvec", "mat2euler",   "mat2quat",   "mat2axis",     "mat2rotvec",  "axis2euler",
    "axis2quat",  "axis2mat",    "axis2rotvec", "rotvec2euler", "rotvec2quat", "rotvec2mat", "rotvec2axis",
    "compose",    "inverse",     "rotate",      "interp",     "check",        "identify",
    "mean",       "align",       "distance",    "random",     "delta"};

// 90 degrees about z in every representation, derived by hand (default conventions).
const std::map<std::string, std::vector<double>> kRz90 = {
    {"euler", {0, 0, 90}},
    {"quat", {0.7071067811865476, 0, 0, 0.7071067811865476}},
    {"mat", {0, -1, 0, 1, 0, 0, 0, 0, 1}},
    {"axis", {0, 0, 1, 90}},
    {"rotvec", {0, 0, 1.5707963267948966}},
};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<double>& values) {
  for (double v : values) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    args.push_back(s.str());
  }
  return args;
}

}  // namespace

TEST_CASE("cli: orient --help lists every command, --version names the version") {
  const auto r = run_orient({"--help"});
  CHECK(r.status == 0);
  for (const auto& c : kCommands) CHECK(r.out.find(c) != std::string::npos);
  const auto v = run_orient({"--version"});
  CHECK(v.status == 0);
  CHECK(v.out.rfind("orient 0.", 0) == 0);
}

TEST_CASE("cli: every command's --help shows an example whose output is exactly what it prints") {
  for (const auto& c : kCommands) {
    const auto help = run_orient({c, "--help"});
    INFO(c << "\n" << help.out);
    REQUIRE(help.status == 0);
    // identify tries every convention itself; every other command takes them (SPEC).
    CHECK((help.out.find("--order") != std::string::npos) == (c != "identify"));
    const std::size_t at = help.out.find("  $ orient ");
    REQUIRE(at != std::string::npos);
    const std::size_t eol = help.out.find('\n', at);
    const std::string command = help.out.substr(at + 11, eol - at - 11);
    // The output shown: the indented lines after the command.
    std::string shown;
    for (std::size_t from = eol + 1; from < help.out.size() && help.out.compare(from, 2, "  ") == 0;) {
      const std::size_t end = help.out.find('\n', from);
      shown += help.out.substr(from + 2, end - from - 2) + "\n";
      from = end + 1;
    }
    const auto run = run_orient(words(command));
    CHECK(run.status == (c == "check" ? 1 : 0));  // check's example is a wrong answer
    CHECK(run.out == shown);
  }
}

TEST_CASE("cli: convert between every pair of representations (90 degrees about z)") {
  for (const auto& [from, in] : kRz90) {
    for (const auto& [to, expected] : kRz90) {
      const auto r = run_orient(with({"convert", "--from", from, "--to", to}, in));
      INFO(from << " -> " << to << ": " << r.out << r.err);
      REQUIRE(r.status == 0);
      const std::vector<double> got = numbers(r.out);
      REQUIRE(got.size() == expected.size());
      for (std::size_t n = 0; n < got.size(); ++n) CHECK(got[n] == Approx(expected[n]).margin(1e-15));
    }
  }
}

TEST_CASE("cli: the <a>2<b> commands are convert with --from and --to preset") {
  const auto a = run_orient(words("euler2quat 10 20 30"));
  const auto b = run_orient(words("convert --from euler --to quat 10 20 30"));
  CHECK(a.out == b.out);
  const auto c = run_orient(words("quat2axis 0.5 0.5 0.5 0.5"));
  const std::vector<double> expected = {1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0),
                                        120};  // (1,1,1)/sqrt 3, cos 60 = 0.5
  const std::vector<double> got = numbers(c.out);
  REQUIRE(got.size() == 4);
  for (std::size_t n = 0; n < 4; ++n) CHECK(got[n] == Approx(expected[n]).margin(1e-13));
}

TEST_CASE("cli: negative values are plain arguments, -.5 included, and commas separate") {
  const auto a = run_orient(words("euler2quat -30 0 0"));
  REQUIRE(a.status == 0);
  CHECK(numbers(a.out)[1] == Approx(-0.25881904510252074));
  const auto b = run_orient(words("quat2mat -.5 .5 .5 .5"));
  CHECK(b.status == 0);
  const auto c = run_orient(words("euler2quat 45,45,45"));
  CHECK(c.out == run_orient(words("euler2quat 45 45 45")).out);
}

TEST_CASE("cli: --radians, --scalar-last, --canonical and --precision") {
  CHECK(numbers(run_orient(words("euler2quat --radians 0 0 3.141592653589793")).out)[3] == 1);
  CHECK(run_orient(words("euler2quat --scalar-last 0 0 90")).out ==
        "0 0 0.7071067811865476 0.7071067811865476\n");
  CHECK(run_orient(words("quat2euler --radians 0 0 0 1")).out == "0 0 3.141592653589793\n");
  CHECK(run_orient(words("compose --canonical 0 1 0 0  0 1 0 0")).out == "1 0 0 0\n");
  CHECK(run_orient(words("euler2quat --precision 3 45 45 45")).out == "0.845 0.191 0.462 0.191\n");
}

TEST_CASE("cli: default output is the decimal a result stands for, --exact the double itself") {
  // Blender's 30 degrees about its z (up) is 30 degrees about three.js's y (up): 0 30 0.
  const std::string b2t = "convert --from euler --to euler --preset blender --to-preset three 0 0 30";
  CHECK(run_orient(words(b2t)).out == "0 30 0\n");
  const std::vector<double> exact = numbers(run_orient(words(b2t + " --exact")).out);
  REQUIRE(exact.size() == 3);
  CHECK(exact[1] != 30);  // the double computed: within a few ulps, printed as it is
  CHECK(std::abs(exact[1] - 30) < 1e-12);
  // An exact quarter turn through a quaternion and back: zeros, not 2.2e-16.
  const auto quat = run_orient(words("mat2quat 0 -1 0 1 0 0 0 0 1"));
  CHECK(run_orient(words("quat2mat"), quat.out).out == "0 -1 0 1 0 0 0 0 1\n");
  const std::vector<double> m = numbers(run_orient(words("quat2mat --exact"), quat.out).out);
  REQUIRE(m.size() == 9);
  CHECK(m[0] != 0);
  CHECK(std::abs(m[0]) < 1e-15);
  // Gimbal lock of x-y-z at beta = 90: only alpha - gamma = 10 - 20 is defined, gamma 0.
  const auto locked = run_orient(words("euler2quat 10 90 20"));
  CHECK(run_orient(words("quat2euler"), locked.out).out == "-10 90 0\n");
  // Just past 180 about x: -179.99999999999997 cleaned is -180, written 180 as the range
  // (-180, 180] says; with --continuous (angles in no range) it stays -180.
  CHECK(run_orient(words("quat2euler -- -1e-16 1 0 0")).out == "180 0 0\n");
  CHECK(run_orient(words("quat2euler --exact -- -1e-16 1 0 0")).out == "-179.99999999999997 0 0\n");
  CHECK(run_orient(words("quat2euler --continuous -- -1e-16 1 0 0")).out == "-180 0 0\n");
  // sin 30 is 0.5; cos 30 stands for no short decimal and is written exactly.
  const auto r30 = run_orient(words("euler2mat 30 0 0"));
  CHECK(r30.out.find(" -0.5 0 0.5 ") != std::string::npos);
  CHECK(numbers(r30.out)[4] == numbers(run_orient(words("euler2mat --exact 30 0 0")).out)[4]);
  CHECK(std::abs(numbers(r30.out)[4] - std::sqrt(3.0) / 2) < 1e-15);
  // A rotated point at its length; a composed translation at its length.
  CHECK(run_orient(words("rotate --by 0.7071067811865476,0,0,0.7071067811865476 1 0 0")).out == "0 1 0\n");
  CHECK(run_orient(words("compose --pose 1 2 3 0.7071067811865476 0 0 0.7071067811865476 "
                         "1 0 0 0.7071067811865476 0 0 0.7071067811865476")).out ==
        "1 3 3 0 0 0 1\n");
  // The same in named records; --precision rounds on its own and contradicts --exact.
  CHECK(run_orient(words("quat2euler --format csv --output-format jsonl"), "w,x,y,z\n0.9659258262890683,0,0,0.25881904510252074\n").out ==
        "{\"alpha\":0,\"beta\":0,\"gamma\":30}\n");
  const auto both = run_orient(words("quat2euler --exact --precision 3 1 0 0 0"));
  CHECK(both.status == 2);
  CHECK(both.err.find("--exact and --precision contradict each other") != std::string::npos);
}

TEST_CASE("cli: matrices in and out: --4x4, --column-major, --row-vectors") {
  CHECK(run_orient(words("euler2mat 0 0 90")).out == "0 -1 0 1 0 0 0 0 1\n");
  CHECK(run_orient(words("euler2mat --row-vectors 0 0 90")).out == "0 1 0 -1 0 0 0 0 1\n");
  CHECK(run_orient(words("euler2mat --column-major 0 0 90")).out == "0 1 0 -1 0 0 0 0 1\n");
  CHECK(run_orient(words("euler2mat --4x4 0 0 90")).out == "0 -1 0 0 1 0 0 0 0 0 1 0 0 0 0 1\n");
  CHECK(run_orient(words("mat2euler 0 -1 0 0 1 0 0 0 0 0 1 0 0 0 0 1")).out == "0 0 90\n");
  CHECK(run_orient(words("mat2euler --column-major 0 1 0 -1 0 0 0 0 1")).out == "0 0 90\n");
}

TEST_CASE("cli: Euler orders, intrinsic and extrinsic, proper and Tait-Bryan") {
  // Intrinsic ZYX (yaw, pitch, roll) = extrinsic xyz with the angles reversed.
  CHECK(run_orient(words("euler2quat --order ZYX 30 20 10")).out ==
        run_orient(words("euler2quat --order xyz 10 20 30")).out);
  // Intrinsic XYZ is glRotatef's order: 90 about x, then about the new y.
  CHECK(run_orient(words("euler2mat --order XYZ 90 90 0")).out == "0 0 1 1 0 0 0 1 0\n");
  CHECK(run_orient(words("euler2mat --order xyz 90 90 0")).out == "0 1 0 0 0 -1 -1 0 0\n");
  // 90 about z then, in zxz, nothing else: (90, 0, 0) at gimbal lock.
  const auto r = run_orient(words("quat2euler --order zxz 0.7071067811865476 0 0 0.7071067811865476"));
  CHECK(numbers(r.out) == std::vector<double>{90, 0, 0});
  CHECK(r.err.find("gimbal lock") != std::string::npos);
}

TEST_CASE("cli: compose applies the rightmost first, --left and --right fix a factor") {
  // 90 about x, then 90 about z: takes y to z (x first) then z stays: rotate confirms.
  const std::string qx = "0.7071067811865476 0.7071067811865476 0 0";
  const std::string qz = "0.7071067811865476 0 0 0.7071067811865476";
  const auto c = run_orient(words("compose " + qz + " " + qx));
  const auto p = run_orient(words("rotate " + c.out + " 0 1 0"));
  const std::vector<double> got = numbers(p.out);
  CHECK(got[0] == Approx(0).margin(1e-15));
  CHECK(got[1] == Approx(0).margin(1e-15));
  CHECK(got[2] == Approx(1));
  const auto s = run_orient({"compose", "--left", qz}, qx + "\n");
  CHECK(s.out == c.out);
  const auto t = run_orient({"compose", "--right", qx}, qz + "\n");
  CHECK(t.out == c.out);
  // 30 then 60 degrees about z: 90 (sin 15 and cos 15 are rounded: compare numbers).
  const std::vector<double> e =
      numbers(run_orient(words("compose --from euler --to euler 0 0 30  0 0 60")).out);
  REQUIRE(e.size() == 3);
  CHECK(e[2] == Approx(90).epsilon(1e-14));
}

TEST_CASE("cli: rotate a point, and rotate a stream of points with --by") {
  const auto r = run_orient(words("rotate 0.9238795325112867 0.3826834323650898 0 0  0 1 0"));
  const std::vector<double> p = numbers(r.out);
  CHECK(p[0] == 0);
  CHECK(p[1] == Approx(std::sqrt(0.5)));
  CHECK(p[2] == Approx(std::sqrt(0.5)));
  const auto s = run_orient({"rotate", "--from", "euler", "--by", "0 0 90"}, "1 0 0\n0 1 0\n");
  CHECK(s.out == "0 1 0\n-1 0 0\n");
}

TEST_CASE("cli: a text stream is converted record by record") {
  const auto r = run_orient({"euler2quat"}, "0 0 0\n\n# comment\n0 0 180\n90 0 0\n");
  REQUIRE(r.status == 0);
  // cos 45 = sin 45 = sqrt(1/2), correctly rounded 0.7071067811865476.
  CHECK(r.out == "1 0 0 0\n0 0 0 1\n0.7071067811865476 0.7071067811865476 0 0\n");
}

TEST_CASE("cli: a pipeline of two commands keeps the rotation") {
  const auto r = run_shell("\"$ORIENT\" euler2quat | \"$ORIENT\" quat2mat --4x4", "0 0 90\n");
  CHECK(r.status == 0);
  CHECK(r.out == "0 -1 0 0 1 0 0 0 0 0 1 0 0 0 0 1\n");
}

TEST_CASE("cli: --input and --output files") {
  char name[] = "/tmp/orient-io-XXXXXX";
  const int fd = mkstemp(name);
  REQUIRE(fd >= 0);
  close(fd);
  const std::string in = std::string(name) + ".in", out = std::string(name) + ".out";
  run_shell("printf '0 0 90\\n' > " + in);
  const auto r = run_orient({"euler2quat", "--input", in, "--output", out});
  CHECK(r.status == 0);
  CHECK(run_shell("cat " + out).out == "0.7071067811865476 0 0 0.7071067811865476\n");
  std::remove(name);
  std::remove(in.c_str());
  std::remove(out.c_str());
}

TEST_CASE("cli: --unbuffered writes each record before the next is read") {
  // Line by line through pipes: the second input line is sent only after the first
  // output line has arrived, so a buffering orient would never answer (the poll's
  // timeout turns that hang into a failure; nothing here measures time).
  int in[2], out[2];
  REQUIRE(pipe(in) == 0);
  REQUIRE(pipe(out) == 0);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    dup2(in[0], 0);
    dup2(out[1], 1);
    close(in[1]);
    close(out[0]);
    execl(ORIENT_BINARY, ORIENT_BINARY, "euler2quat", "--unbuffered", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  auto read_line = [&]() {
    std::string line;
    char c = 0;
    for (;;) {
      pollfd p{out[0], POLLIN, 0};
      if (poll(&p, 1, 20000) <= 0 || read(out[0], &c, 1) != 1) return line + "<no answer>";
      if (c == '\n') return line;
      line += c;
    }
  };
  CHECK(write(in[1], "0 0 180\n", 8) == 8);
  CHECK(read_line() == "0 0 0 1");
  CHECK(write(in[1], "0 0 0\n", 6) == 6);
  CHECK(read_line() == "1 0 0 0");
  close(in[1]);
  int status = 0;
  waitpid(pid, &status, 0);
  close(out[0]);
  CHECK(WEXITSTATUS(status) == 0);
}

TEST_CASE("cli: mistakes get orient's own message and the nearest name") {
  const auto rep = run_orient(words("convert --from quaternion 1 0 0 0"));
  CHECK(rep.status == 2);
  CHECK(rep.err.find("--from: unknown representation 'quaternion'; one of euler, quat, mat, axis, rotvec, mrp; did you mean quat?") !=
        std::string::npos);
  CHECK(run_orient(words("convert --from 1 --to 0 1 0 0")).status == 2);  // the enum's numbers are no names
  const auto command = run_orient(words("quat2eulr 1 0 0 0"));
  CHECK(command.status == 2);
  CHECK(command.err.find("unknown command 'quat2eulr'; did you mean quat2euler?") != std::string::npos);
  const auto option = run_orient(words("euler2quat --ordr xyz 1 2 3"));
  CHECK(option.status == 2);
  CHECK(option.err.find("unknown option --ordr; did you mean --order?") != std::string::npos);
  CHECK(run_orient(words("convert --format jsn 1 0 0 0")).err.find("did you mean json?") != std::string::npos);
  CHECK(run_orient(words("interp --method slrp 1 0 0 0 0 0 0 1 --at 0.5")).err.find("did you mean slerp?") != std::string::npos);
  for (const char* internal : {"TEXT", "ENUM", "INT", "FLOAT", "->"}) {
    INFO(internal);
    CHECK(run_orient(words("interp --help")).out.find(internal) == std::string::npos);
  }
}

TEST_CASE("cli: -- ends the options, orient help is --help") {
  // 5 degrees about -z after "--", in that order.
  CHECK(run_orient(words("euler2quat -- 0 0 -5")).out == run_orient(words("euler2quat 0 0 -5")).out);
  CHECK(run_orient(words("help")).out == run_orient(words("--help")).out);
  CHECK(run_orient(words("help interp")).out == run_orient(words("interp --help")).out);
  CHECK(run_orient(words("help nope")).status == 2);
}
