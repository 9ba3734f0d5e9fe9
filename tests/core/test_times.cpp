// Exact times: read, compared, subtracted and written back as they were written.
#include <catch2/catch.hpp>

#include <string>

#include "core/times.hpp"

using namespace orient;

namespace {
Rational t(const char* text) {
  const std::optional<Rational> r = parse_time(text);
  REQUIRE(r.has_value());
  return *r;
}
}  // namespace

TEST_CASE("times: nanosecond stamps and nine-decimal epochs are read and written digit for digit") {
  for (const char* text : {"1403636579758555392", "1700000000.123456789", "0.5", "-2", "0", "13.864", "9223372036854775807",
                           "1234567890.1234567891234"}) {
    INFO(text);
    CHECK(time_text(t(text)) == text);
  }
  CHECK(time_text(t("1.5e3")) == "1500");
  CHECK(time_text(t("2.50")) == "2.5");
  CHECK(time_text(Rational{1, 3}) == "0.3333333333333333");  // (no terminating decimal: the double)
  CHECK_FALSE(parse_time("1/30").has_value());
  CHECK_FALSE(parse_time("x").has_value());
}

TEST_CASE("times: exact comparison and arithmetic at the size of nanosecond stamps") {
  const Rational a = t("1403636579758555392"), b = t("1403636579758555393");
  CHECK(compare(a, b) == -1);
  CHECK(compare(b, a) == 1);
  CHECK(compare(a, a) == 0);
  // 1700000000.123456789 and 1700000000.1234567891: as doubles they are one number.
  CHECK(compare(t("1700000000.123456789"), t("1700000000.1234567891")) == -1);
  CHECK(compare(Rational{-7, 2}, Rational{-10, 3}) == -1);  // -3.5 < -3.333
  CHECK(compare(Rational{1, 3}, Rational{2, 6}) == 0);
  CHECK(time_text(*difference(b, a)) == "1");
  CHECK(time_text(*difference(t("1700000000.173456789"), t("1700000000.123456789"))) == "0.05");
  // 10^9/30 ends in no decimal: written as the double nearest it.
  CHECK(std::stod(time_text(*product(Rational{1, 30}, Rational{1000000000, 1}))) == 1e9 / 30);
  CHECK(time_text(*quotient(Rational{1, 4}, Rational{1, 100})) == "25");
}

TEST_CASE("times: options in seconds or with their unit, frames at a rate") {
  const auto dt = parse_quantity("10ms");
  REQUIRE(dt.has_value());
  CHECK(dt->unit == TimeUnit::ms);
  CHECK(time_text(dt->value) == "10");
  CHECK(parse_quantity("0.0333333")->decimals == 7);
  CHECK(parse_quantity("1/30")->decimals == -1);
  CHECK_FALSE(parse_quantity("0.25")->unit.has_value());
  CHECK(time_text(per_second(TimeUnit::ns, {})) == "1000000000");
  CHECK(time_text(per_second(TimeUnit::frames, Rational{24, 1})) == "24");
}

TEST_CASE("times: a decimal that rounds a simple fraction, and short decimals that are exact") {
  CHECK(time_text(*rounded_fraction(t("0.0333333"), 7)) == "0.03333333333333333");  // 1/30
  const std::optional<Rational> r = rounded_fraction(t("0.0333333"), 7);
  CHECK((r->num == 1 && r->den == 30));
  const std::optional<Rational> f = rounded_fraction(t("0.0416667"), 7);
  CHECK((f->num == 1 && f->den == 24));
  CHECK((rounded_fraction(t("0.016667"), 6)->den == 60));
  for (const char* exact : {"0.25", "0.1", "0.04", "0.5", "0.033", "0.0333", "0.125"}) {
    INFO(exact);
    const std::string s = exact;
    CHECK_FALSE(rounded_fraction(t(exact), static_cast<int>(s.size() - s.find('.') - 1)).has_value());
  }
}
