// distance A B: the angle between two rotations (as check measures it, without a verdict),
// per record of a stream (two rotations a record), or of each record from --to-reference R.
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/quaternion.hpp"

namespace orient::cli {

namespace {

struct DistanceOptions {
  CommonOptions common;
  Rep from = Rep::quat;
  std::string reference;  // --to-reference: one rotation every record is measured from
};

int run_distance(const DistanceOptions& o, const std::vector<std::string>& args) {
  const Convention conv = o.common.convention();
  std::optional<UnitQuat> reference;
  if (!o.reference.empty()) {
    Notes notes;
    try {
      reference = decode(o.from, parse_values("--to-reference", o.reference), conv, notes);
    } catch (const InvalidValue& e) {
      throw UsageError(std::string("--to-reference: ") + e.what());
    }
  }
  const double unit = conv.unit == AngleUnit::degrees ? 180 / kPi : 1;
  Flow m;
  auto half = [&](std::size_t n) -> std::size_t {
    for (std::size_t c : value_counts(o.from)) {
      if (n == 2 * c) return c;
    }
    return 0;
  };
  m.accepts = [&](std::size_t n, bool) { return reference ? takes_count(o.from, n) : half(n) != 0; };
  m.expects = reference ? describe_values(o.from, conv) : "two rotations of " + describe_values(o.from, conv);
  m.map = [&](std::span<const double> in, std::vector<double>& out, Notes& notes) {
    if (reference) {
      out.push_back(angle_between(*reference, decode(o.from, in, conv, notes)) * unit);
      return;
    }
    const std::size_t n = half(in.size());
    const UnitQuat a = decode(o.from, in.first(n), conv, notes);
    UnitQuat b;
    try {
      b = decode(o.from, in.subspan(n), conv, notes);
    } catch (const InvalidValue& e) {
      rethrow_at(e, static_cast<int>(n));
    }
    out.push_back(angle_between(a, b) * unit);
  };
  // Named records: the rotation's fields (with --to-reference), or 1 and 2 after each name.
  for (std::size_t count : value_counts(o.from)) {
    std::vector<io::Family> in = rotation_families(o.from, conv, count, reference ? "" : "1");
    if (!reference) in.push_back(rotation_families(o.from, conv, count, "2").front());
    m.layouts.push_back(io::Layout::flat(std::move(in), {io::OutNames{{{"angle"}}, -1}}));
  }
  m.scales = {Scale{Scale::Kind::fixed, half_turn(conv.unit)}};
  return run_flow(o.common, args, m);
}

}  // namespace

void setup_distance(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<DistanceOptions>();
  CLI::App* cmd = app.add_subcommand("distance", "The angle between two rotations (degrees; --radians)");
  cmd->allow_extras();
  add_rep_option(*cmd, "--from", opts->from, "Representation of the rotations (default quat)");
  cmd->add_option("--to-reference", opts->reference, "Measure every record from this rotation")->type_name("VALUES");
  add_options(*cmd, opts->common, kConventions | kRecordsIn | kRecordsOut | kErrors | kStrict);
  cmd->footer(
      "Values: two rotations (or, with --to-reference, one), as --from says. The angle of\n"
      "the rotation from one to the other, 2 atan2(|v|, |w|) of q1^-1 q2, in [0, 180].\n\n"
      "Example (the identity and 90 degrees about z):\n"
      "  $ orient distance 1 0 0 0  0.7071067811865476 0 0 0.7071067811865476\n"
      "  90\n");
  cmd->callback([cmd, opts, &ctx] { ctx.status = run_distance(*opts, command_values(*cmd)); });
}

}  // namespace orient::cli
