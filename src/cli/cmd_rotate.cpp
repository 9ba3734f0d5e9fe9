// rotate: p' = q p q^-1 for a rotation, then a point (p' = R p + t for a --pose).
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "cli/explain.hpp"
#include "core/errors.hpp"
#include "core/pose.hpp"
#include "core/quaternion.hpp"

namespace orient::cli {

namespace {

struct RotateOptions {
  CommonOptions common;
  Rep from = Rep::quat;
  std::string by;  // a rotation fixed for every record; then each record is a point
};

int run_rotate(const RotateOptions& o, const std::vector<std::string>& args) {
  const Convention conv = o.common.convention();
  const Convention out_conv = o.common.output_convention();
  std::optional<Pose> by;  // (a rotation: a pose without a translation)
  if (!o.by.empty()) {
    Notes notes;
    const std::vector<double> v = parse_values("--by", o.by);
    try {
      by = decode_pose(o.from, v, conv, notes);
    } catch (const InvalidValue& e) {
      throw UsageError(std::string("--by: ") + e.what());
    }
  }
  const bool clean = o.common.cleans();
  Flow m;
  m.accepts = [&](std::size_t n, bool) {
    return by ? n == 3 : n > 3 && takes_count(o.from, n - 3, conv);
  };
  m.expects = by ? std::string("3 point coordinates (x y z)")
                 : describe_values(o.from, conv) + " then 3 point coordinates";
  m.map = [&](std::span<const double> in, std::vector<double>& out, Notes& notes) {
    const std::size_t rot = in.size() - 3;
    for (std::size_t n = rot; n < in.size(); ++n) {
      if (!std::isfinite(in[n])) {
        throw InvalidValue("not a finite number in the point", static_cast<int>(n));
      }
    }
    const std::span<const double> r = in.first(rot);  // (decoded into the reference frame)
    const Pose t = by ? *by : decode_pose(o.from, r, conv, notes);
    Vec3 p(in[rot], in[rot + 1], in[rot + 2]);
    if (conv.frame) p = conv.frame->to_reference * p;  // the point, as the rotation, in the
    p = written(transform(t, Traced::input(p)), clean);  // reference frame, then out of it
    if (out_conv.frame) p = glm::transpose(out_conv.frame->to_reference) * p;
    out.insert(out.end(), {p.x, p.y, p.z});
  };
  // Named records: the rotation's fields and px py pz; with --by, px py pz or x y z.
  const io::Family point{{{"px", "py", "pz"}, {"x", "y", "z"}}, io::Family::Role::value};
  for (std::size_t count : value_counts(o.from, conv)) {
    std::vector<io::Family> in;
    if (!by) in = rotation_families(o.from, conv, count);
    in.push_back(point);
    const int at = static_cast<int>(in.size()) - 1;  // the point's names are kept
    m.layouts.push_back(io::Layout::flat(std::move(in), {io::OutNames{point.forms, at}}));
    if (by) break;
  }
  m.scales.assign(3, Scale{});  // (cleaned by written(): each component at its own terms' scale)
  m.explain = [&](std::span<const double> v) { return explain_rotate(o.from, {o.common, conv, out_conv}, v, by); };
  return run_flow(o.common, args, m);
}

}  // namespace

void setup_rotate(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<RotateOptions>();
  CLI::App* cmd = app.add_subcommand("rotate", "Rotate points: p' = q p q^-1");
  cmd->allow_extras();
  add_rep_option(*cmd, "--from", opts->from, "Representation of the rotation (default quat)");
  cmd->add_option("--by", opts->by, "A rotation fixed for every record; records are points")->type_name("VALUES");
  add_options(*cmd, opts->common, kConventions | kOutputFrame | kPose | kRecordsIn | kRecordsOut | kErrors | kStrict);
  cmd->footer(
      "Values: the rotation's values, then the point's x y z.\n\n"
      "Example (90 degrees about z takes x to y):\n"
      "  $ orient rotate 0.7071067811865476 0 0 0.7071067811865476  1 0 0\n"
      "  0 1 0\n");
  cmd->callback([cmd, opts, &ctx] {
    opts->common.explain = ctx.explain;
    ctx.status = run_rotate(*opts, command_values(*cmd));
  });
}

}  // namespace orient::cli
