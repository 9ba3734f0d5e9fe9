// Values compared within a tolerance, each in its own CHECK, so that a failure names the
// one that differs (the CLI tests' numbers read back from orient's output).
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

namespace orient::test {

inline void check_close(const std::vector<double>& got, const std::vector<double>& want,
                        double tolerance = 1e-12) {
  REQUIRE(got.size() == want.size());
  for (std::size_t n = 0; n < got.size(); ++n) CHECK(std::abs(got[n] - want[n]) <= tolerance);
}

}  // namespace orient::test
