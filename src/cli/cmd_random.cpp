// random --count N [--seed S]: rotations uniformly distributed over all of them
// (Shoemake's method), in any representation; the same seed gives the same rotations.
#include <charconv>
#include <cstdint>
#include <memory>
#include <string>
#include <fcntl.h>
#include <unistd.h>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "cli/files.hpp"
#include "core/average.hpp"
#include "io/format.hpp"
#include "io/output.hpp"

namespace orient::cli {

namespace {

struct RandomOptions {
  CommonOptions common;
  Rep to = Rep::quat;
  std::string count = "1";  // (read as text: a count or seed that does not fit is refused,
  std::string seed = "1";   // not saturated)
};

// A whole number of 0 to 2^64 - 1 written as decimal digits, or a usage error naming `flag`.
std::uint64_t whole(const std::string& flag, const std::string& text) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
    throw UsageError(flag + " " + text + ": give a whole number from 0 to 18446744073709551615");
  }
  return v;
}

int run_random(const RandomOptions& o, const std::vector<std::string>& args) {
  if (!args.empty()) throw UsageError("random takes no values: give --count and --seed");
  const std::uint64_t count = whole("--count", o.count), seed = whole("--seed", o.seed);
  const Convention conv = o.common.output_convention();
  Fd out_fd(STDOUT_FILENO);
  if (!o.common.output.empty()) out_fd.open(o.common.output, O_WRONLY | O_CREAT | O_TRUNC, "writing");
  io::Output output(out_fd.get(), o.common.unbuffered || ::isatty(out_fd.get()) != 0);
  const io::Format format = o.common.output_format.empty() ? io::Format::text : *io::parse_format(o.common.output_format);
  const std::unique_ptr<io::Writer> writer = o.common.writer(output, format);
  const std::optional<io::Cleaner> cleaner = o.common.cleaner(value_scales(o.to, conv));
  std::vector<std::string> names = field_names(o.to, conv, output_count(o.to, conv));  // named formats
  if (!o.common.to_columns.empty()) {  // --to-columns: these names instead
    std::string error;
    const std::optional<io::ColumnGroup> given = io::parse_column_group(o.common.to_columns, error);
    if (!given || given->names.size() != names.size()) {
      throw UsageError("--to-columns " + o.common.to_columns + ": give " + std::to_string(names.size()) + " field names");
    }
    names = given->names;
  }
  const io::Layout layout = io::Layout::written(names);
  io::Record shape;
  if (format != io::Format::text) shape.layout = &layout;
  Random random(seed);
  std::vector<double> values;
  Notes notes;
  for (std::uint64_t k = 0; k < count; ++k) {
    values.clear();
    encode(o.to, random.rotation(), conv, values, notes);
    if (cleaner) cleaner->apply(values);
    writer->write(shape, values);
  }
  writer->finish();
  output.flush();
  return kSuccess;
}

}  // namespace

void setup_random(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<RandomOptions>();
  CLI::App* cmd = app.add_subcommand("random", "Uniformly distributed random rotations, reproducible from a seed");
  add_rep_option(*cmd, "--to", opts->to, "Representation written (default quat)", true);
  cmd->add_option("--count", opts->count, "How many (default 1)")->type_name("N");
  cmd->add_option("--seed", opts->seed, "The generator's seed (default 1): the same seed, the same rotations")
      ->type_name("S");
  cmd->allow_extras();
  add_options(*cmd, opts->common, kConventions | kOutputConventions | kOutputFrame | kRecordsOut);
  cmd->footer(
      "Shoemake's method on splitmix64's numbers: every rotation equally likely, the angle's\n"
      "distribution (theta - sin theta)/pi, written with w >= 0.\n\n"
      "Example:\n"
      "  $ orient random --seed 7 --precision 3 --count 2\n"
      "  0.082 0.777 -0.365 0.507\n"
      "  0.190 -0.617 0.763 0.003\n");
  cmd->callback([cmd, opts, &ctx] { ctx.status = run_random(*opts, command_values(*cmd)); });
}

}  // namespace orient::cli
