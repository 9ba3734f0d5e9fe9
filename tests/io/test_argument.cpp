#include <catch2/catch.hpp>

#include "io/text.hpp"

using namespace orient::io;

TEST_CASE("append_argument: commas and trailing commas as pasted from a slide") {
  Record rec;
  std::size_t n = 0;
  for (const char* a : {"-0.46,", "-0.21,", "-0.41,", "0.75"}) append_argument(rec, a, n);
  CHECK(rec.values == std::vector<double>{-0.46, -0.21, -0.41, 0.75});
  append_argument(rec, "1,2,3", n);
  CHECK(rec.values.size() == 7);
  CHECK(rec.columns.back() == 7);
  CHECK_THROWS_AS(append_argument(rec, "1,,x", n), InputError);
}

TEST_CASE("Position: SOURCE:LINE:COLUMN, and value numbers on the command line") {
  CHECK(Position{"poses.csv", 12, 7}.text() == "poses.csv:12:7");
  CHECK(Position{"poses.csv", 12, 0}.text() == "poses.csv:12");
  CHECK(Position{"command line", 0, 2}.text() == "command line: value 2");
}
