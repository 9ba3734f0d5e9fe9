// Writes N rows of random Euler angles (degrees, xyz) for the benchmarks:
//   gen N csv | jsonl | jsonl-objects | csv-header
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <string_view>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: gen N csv|csv-header|jsonl|jsonl-objects\n");
    return 2;
  }
  const long n = std::strtol(argv[1], nullptr, 10);
  const std::string_view kind = argv[2];
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> angle(-180, 180), middle(-90, 90);
  std::string out;
  if (kind == "csv-header") out += "alpha,beta,gamma\n";
  char buf[32];
  auto num = [&](double v) {
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6);
    out.append(buf, r.ptr);
  };
  for (long i = 0; i < n; ++i) {
    const double a = angle(rng), b = middle(rng), c = angle(rng);
    if (kind == "jsonl") {
      out += '[', num(a), out += ',', num(b), out += ',', num(c), out += "]\n";
    } else if (kind == "jsonl-objects") {
      out += "{\"alpha\":", num(a), out += ",\"beta\":", num(b), out += ",\"gamma\":", num(c),
          out += "}\n";
    } else {
      num(a), out += ',', num(b), out += ',', num(c), out += '\n';
    }
    if (out.size() > (1 << 16)) {
      std::fwrite(out.data(), 1, out.size(), stdout);
      out.clear();
    }
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}
