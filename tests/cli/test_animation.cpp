// Animation streams (issue 12): continuity, exact times, keyframes as tools write them.
// Expected values are derived by hand in each case.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "support/process.hpp"

using orient::test::has;
using orient::test::numbers;
using orient::test::run_orient;
using orient::test::words;

TEST_CASE("continuous: quaternions keep the sign nearest the previous one") {
  // (0.6, 0.8, 0, 0) then (-0.8, -0.6, 0, 0): their dot is -0.96, so the second is negated.
  CHECK(run_orient(words("convert --continuous --format csv"), "0.6,0.8,0,0\n-0.8,-0.6,0,0\n").out ==
        "0.6,0.8,0,0\n0.8,0.6,0,0\n");
  // Without the flag, as computed.
  CHECK(run_orient(words("convert --format csv"), "0.6,0.8,0,0\n-0.8,-0.6,0,0\n").out ==
        "0.6,0.8,0,0\n-0.8,-0.6,0,0\n");
  // interp's keyframes are written as given, and continuously with the flag: the same
  // rotation twice, with opposite signs.
  CHECK(run_orient(words("interp --continuous --at 0,1"), "t,w,x,y,z\n0,1,0,0,0\n1,-1,0,0,0\n").out ==
        "t,w,x,y,z\n0,1,0,0,0\n1,1,0,0,0\n");
  CHECK(run_orient(words("convert --continuous --canonical 1 0 0 0")).status == 2);
}

TEST_CASE("continuous: Euler angles by whole turns and the second solution") {
  // A turn about z through 180 degrees: 170, then -170 read as 190, -150 as 210; 160 is
  // nearer 210 as it is (50 degrees) than as 520.
  CHECK(run_orient(words("convert --from euler --to euler --continuous --format csv"),
                   "0,0,170\n0,0,-170\n0,0,-150\n0,0,160\n").out == "0,0,170\n0,0,190\n0,0,210\n0,0,160\n");
  // Ry(95) in xyz is written (180, 85, 180); after (0, 85, 0) its second solution
  // (180 + 180, 180 - 85, 180 + 180), less two whole turns, is (0, 95, 0): 10 degrees away.
  const std::string ry = "0,85,0\n0,95,0\n";
  const auto quats = run_orient(words("euler2quat --format csv"), ry);
  CHECK(run_orient(words("quat2euler --format csv"), quats.out).out == "0,85,0\n180,85,180\n");
  CHECK(run_orient(words("quat2euler --continuous --format csv"), quats.out).out == "0,85,0\n0,95,0\n");
  // A proper sequence: the second solution of (a, b, c) is (a + 180, -b, c + 180). zxz
  // (100, -4, -90) is written (-80, 4, 90), its middle angle in [0, 180]; after (100, 5,
  // -90) the second solution (100, -4, 270), less a whole turn in the third, is nearer.
  const auto proper = run_orient(words("euler2quat --order zxz --format csv"), "100,5,-90\n100,-4,-90\n");
  const auto plain = numbers(run_orient(words("quat2euler --order zxz --format csv"), proper.out).out);
  REQUIRE(plain.size() == 6);
  CHECK(std::abs(plain[3] - (-80)) < 1e-9);  // 280 in (-180, 180]
  CHECK(std::abs(plain[4] - 4) < 1e-9);
  CHECK(std::abs(plain[5] - 90) < 1e-9);
  const auto cont = numbers(run_orient(words("quat2euler --order zxz --continuous --format csv"), proper.out).out);
  REQUIRE(cont.size() == 6);
  CHECK(std::abs(cont[3] - 100) < 1e-9);
  CHECK(std::abs(cont[4] - (-4)) < 1e-9);
  CHECK(std::abs(cont[5] - (-90)) < 1e-9);
}

TEST_CASE("continuous: each --columns group on its own, and --to all, and poses") {
  CHECK(run_orient(words("convert --continuous --columns 1-4 --columns 5-8 --format csv"),
                   "1,0,0,0,0.6,0.8,0,0\n-1,0,0,0,0.8,0.6,0,0\n").out ==
        "1,0,0,0,0.6,0.8,0,0\n1,0,0,0,0.8,0.6,0,0\n");
  CHECK(run_orient(words("convert --continuous --pose --format csv"), "5,6,7,0.6,0.8,0,0\n5,6,7,-0.8,-0.6,0,0\n").out ==
        "5,6,7,0.6,0.8,0,0\n5,6,7,0.8,0.6,0,0\n");
  const auto all = run_orient(words("convert --from euler --to all --continuous --output-format csv"), "0,0,170\n0,0,-170\n");
  const auto v = numbers(all.out.substr(all.out.find('\n') + 1));
  REQUIRE(v.size() == 46);
  CHECK(v[23 + 15] == 190);  // the Euler part's gamma: after w x y z (4) and the matrix (9)
  CHECK(v[23] * v[0] + v[23 + 3] * v[3] > 0);  // the quaternion part kept its sign
}
