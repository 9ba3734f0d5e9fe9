#include "cli/values.hpp"

#include <cctype>
#include <cmath>

#include "cli/errors.hpp"
#include "io/errors.hpp"
#include "io/number.hpp"
#include "io/text.hpp"

namespace orient::cli {

bool looks_like_option(const std::string& arg) {
  return arg.size() >= 2 && arg[0] == '-' && !io::parse_value(arg, AngleUnit::degrees) && !arg.starts_with("-pi") &&
         (std::isalpha(static_cast<unsigned char>(arg[1])) != 0 || arg[1] == '-');
}

io::Record command_line_record(const std::vector<std::string>& args, AngleUnit unit) {
  io::Record rec;
  std::size_t value_number = 0;
  for (const std::string& arg : io::join_units(args)) {
    if (looks_like_option(arg)) throw UsageError("unknown option " + arg);
    io::append_argument(rec, arg, value_number, unit);
  }
  return rec;
}

std::string decimal_comma_hint(const std::vector<std::string>& args) {
  for (const std::string& arg : args) {
    for (std::size_t k = 1; k + 1 < arg.size(); ++k) {
      const auto digit = [&](std::size_t i) { return arg[i] >= '0' && arg[i] <= '9'; };
      if (arg[k] == ',' && digit(k - 1) && digit(k + 1) && arg.find(' ') == std::string::npos) {
        std::string dotted = arg;
        dotted[k] = '.';
        std::string hint = "; is ";
        hint.append(arg).append(" one value with a decimal comma? orient reads a comma as a separator: write ");
        return hint.append(dotted);
      }
    }
  }
  return {};
}

Vec3 written(const Traced& v, bool clean) {
  Vec3 out = v.value;
  for (int i = 0; i < 3; ++i) {
    if (clean && !v.exact[static_cast<std::size_t>(i)]) out[i] = io::clean(v.value[i], v.scale[i]);
  }
  return out;
}

std::vector<double> parse_values(const std::string& flag, const std::string& text) {
  io::Record rec;
  std::size_t value_number = 0;
  std::string spaced = text;
  for (char& c : spaced) {
    if (c == ' ' || c == '\t') c = ',';
  }
  try {
    io::append_argument(rec, spaced, value_number);
  } catch (const io::InputError& e) {
    throw UsageError(flag + ": " + e.what());
  }
  return rec.values;
}

Vec3 parse_axis(const std::string& flag, const std::string& text, bool vectors) {
  const bool sign = text.size() == 2 && (text[0] == '+' || text[0] == '-');
  const std::string letter = sign ? text.substr(1) : text;
  if (letter == "x" || letter == "y" || letter == "z") {
    Vec3 a(0.0);
    a[letter[0] - 'x'] = text[0] == '-' ? -1 : 1;
    return a;
  }
  if (!vectors) throw UsageError(flag + " " + text + ": give one of +x -x +y -y +z -z");
  const std::vector<double> v = parse_values(flag, text);
  if (v.size() != 3) {
    throw UsageError(flag + " " + text + ": give x, y or z (-x ...) or three numbers, found " + std::to_string(v.size()) +
                     " values");
  }
  const Vec3 a(v[0], v[1], v[2]);
  const double n = length(a);
  if (!std::isfinite(n) || n == 0) throw UsageError(flag + " " + text + ": the axis has no direction");
  return a / n;
}

}  // namespace orient::cli
