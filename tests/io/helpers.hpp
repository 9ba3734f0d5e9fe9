// Runs bytes through the readers and writers as the program does, from memory, fed in
// pieces of a chosen size.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <functional>
#include <string>

#include "io/format.hpp"
#include "support/chunk_source.hpp"

namespace orient::test {

struct Converted {
  std::string out;
  std::string errors;  // "LINE:COLUMN: message" per bad record, one a line
  io::Format detected = io::Format::text;
};

/// Reads `input` (format detected unless given), maps each record's values with `map`
/// (identity by default), and writes them in `out_format` (default: the input's). Bad
/// records are collected in `errors` and skipped, as --keep-going does.
inline Converted convert(const std::string& input, const io::InputSpec& spec,
                         std::optional<io::Format> in_format = std::nullopt,
                         std::optional<io::Format> out_format = std::nullopt,
                         std::size_t chunk = 1 << 16,
                         std::function<std::vector<double>(const std::vector<double>&)> map = {}) {
  ChunkSource src(input, chunk);
  io::LineInput in(src, "in");
  Converted c;
  c.detected = in_format ? *in_format : io::detect_format(in);
  std::FILE* tmp = std::tmpfile();
  {
    io::Output output(fileno(tmp), false);
    auto reader = io::make_reader(c.detected, in, spec);
    auto writer = io::make_writer(out_format ? *out_format : c.detected, output, -1);
    io::Record rec;
    for (;;) {
      try {
        if (!reader->next(rec)) break;
        writer->write(rec, map ? map(rec.values) : rec.values);
      } catch (const io::InputError& e) {
        c.errors += e.where().text() + ": " + e.what() + "\n";
      }
    }
    writer->finish();
    output.flush();
  }
  std::rewind(tmp);
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, tmp)) > 0;) c.out.append(buf, n);
  std::fclose(tmp);
  return c;
}

/// The layouts of a quaternion in, quaternion out command (w x y z, or nested "quat").
inline io::InputSpec quat_spec() {
  io::InputSpec s;
  const io::Family q{{{"w", "x", "y", "z"}, {"qw", "qx", "qy", "qz"}}};
  s.layouts.push_back(io::Layout::flat({q}, {io::OutNames{q.forms, 0}}));
  s.layouts.push_back(io::Layout::nested_member({"quat"}, {"w", "x", "y", "z"}, "quat", 0));
  return s;
}

}  // namespace orient::test
