#include <catch2/catch.hpp>

#include <sstream>

#include "io/text.hpp"

using namespace orient::io;

TEST_CASE("TextReader: numbers per line, blank and comment lines skipped, columns kept") {
  std::istringstream in("1 2 3\n\n# a comment\n  -4\t5.5   6\r\n");
  TextReader r(in, "poses.txt");
  Record rec;
  REQUIRE(r.next(rec));
  CHECK(rec.values == std::vector<double>{1, 2, 3});
  CHECK(rec.line == 1);
  REQUIRE(r.next(rec));
  CHECK(rec.values == std::vector<double>{-4, 5.5, 6});
  CHECK(rec.line == 4);
  CHECK(rec.columns == std::vector<std::size_t>{3, 6, 12});
  CHECK(!r.next(rec));
}

TEST_CASE("TextReader: a non-number names its line and column") {
  std::istringstream in("1 2 3\n1 x2 3\n");
  TextReader r(in, "stdin");
  Record rec;
  REQUIRE(r.next(rec));
  try {
    r.next(rec);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.where().text() == "stdin:2:3");
    CHECK(std::string(e.what()) == "not a number: \"x2\"");
  }
}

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
