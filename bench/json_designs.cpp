// The JSON designs measured before choosing orient's: nlohmann-json's DOM per line and its
// SAX interface, each doing the floor's work (three angles in, a quaternion out) on JSON
// Lines arrays. bench/run.sh compares them with `orient euler2quat` on the same rows.
//   json_designs dom|sax < rows.jsonl > /dev/null
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

struct Angles : nlohmann::json_sax<nlohmann::json> {
  double v[3] = {0, 0, 0};
  int n = 0;
  bool number(double x) {
    if (n < 3) v[n] = x;
    ++n;
    return true;
  }
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t x) override { return number(static_cast<double>(x)); }
  bool number_unsigned(number_unsigned_t x) override { return number(static_cast<double>(x)); }
  bool number_float(number_float_t x, const string_t&) override { return number(x); }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }
};

void write_quat(const double a[3], std::string& out) {
  constexpr double kHalfDegree = std::numbers::pi / 360;
  const double cx = std::cos(a[0] * kHalfDegree), sx = std::sin(a[0] * kHalfDegree);
  const double cy = std::cos(a[1] * kHalfDegree), sy = std::sin(a[1] * kHalfDegree);
  const double cz = std::cos(a[2] * kHalfDegree), sz = std::sin(a[2] * kHalfDegree);
  const double q[4] = {cz * cy * cx + sz * sy * sx, cz * cy * sx - sz * sy * cx,
                       cz * sy * cx + sz * cy * sx, sz * cy * cx - cz * sy * sx};
  char buf[32];
  out += '[';
  for (int k = 0; k < 4; ++k) {
    if (k != 0) out += ',';
    out.append(buf, std::to_chars(buf, buf + sizeof buf, q[k]).ptr);
  }
  out += "]\n";
}

}  // namespace

int main(int argc, char** argv) {
  const bool sax = argc > 1 && std::strcmp(argv[1], "sax") == 0;
  std::ios::sync_with_stdio(false);
  std::string line, out;
  while (std::getline(std::cin, line)) {
    double a[3];
    if (sax) {
      Angles h;
      nlohmann::json::sax_parse(line, &h);
      std::memcpy(a, h.v, sizeof a);
    } else {
      const nlohmann::json j = nlohmann::json::parse(line);
      for (int k = 0; k < 3; ++k) a[k] = j[static_cast<std::size_t>(k)].get<double>();
    }
    write_quat(a, out);
    if (out.size() >= (1 << 16)) {
      if (::write(1, out.data(), out.size()) < 0) return 4;
      out.clear();
    }
  }
  if (::write(1, out.data(), out.size()) < 0) return 4;
  return 0;
}
