// inverse: the rotation undone, R^T (q*); for a --pose, T^-1 = (R^T, -R^T t).
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "cli/explain.hpp"
#include "core/pose.hpp"

namespace orient::cli {

namespace {

struct InverseOptions {
  CommonOptions common;
  Rep from = Rep::quat;
  Rep to = Rep::quat;  // default: the --from
};

int run_inverse(const InverseOptions& o, const std::vector<std::string>& args) {
  const Convention conv = o.common.convention();
  const Convention out_conv = o.common.output_convention();
  Flow m;
  m.accepts = [&](std::size_t n, bool) { return takes_count(o.from, n, conv); };
  m.expects = describe_values(o.from, conv);
  if (!conv.pose) m.pose_takes = [&](std::size_t n) { Convention p = conv; p.pose = true; return takes_count(o.from, n, p); };
  const bool clean = o.common.cleans();
  m.map = [&](std::span<const double> in, std::vector<double>& out, Notes& notes) {
    const Pose p = decode_pose(o.from, in, conv, notes);
    Pose inv = inverse(p);
    if (conv.pose) inv.t = written(transform(Pose{inv.q}, Traced::input(-p.t)), clean);  // -R^T t, traced
    encode_pose(o.to, inv, out_conv, out, notes);
  };
  m.layouts = rotation_layouts(o.from, o.to, conv, out_conv);
  m.hints = rotation_hints(o.from, conv);
  if (o.to == Rep::all) m.positional = m.layouts.front();
  if (o.common.continuous) m.continuity.emplace(o.to, out_conv);
  m.scales = value_scales(o.to, out_conv, Scale{});  // (the translation cleaned by written())
  m.explain = [&](std::span<const double> v) { return explain_inverse(o.from, o.to, {o.common, conv, out_conv}, v); };
  return run_flow(o.common, args, m);
}

}  // namespace

void setup_inverse(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<InverseOptions>();
  CLI::App* cmd = app.add_subcommand("inverse", "Invert rotations (R^T) or, with --pose, rigid motions");
  cmd->allow_extras();
  add_rep_option(*cmd, "--from", opts->from, "Representation read (default quat)");
  CLI::Option* to = add_rep_option(*cmd, "--to", opts->to, "Representation written (default: the --from)", true);
  add_options(*cmd, opts->common, kRotationStream);
  cmd->footer(
      "Values: one rotation (or pose) as --from says. The inverse of a pose p' = R p + t is\n"
      "p = R^T p' - R^T t.\n\nExample (90 degrees about z, then t = (1, 2, 3)):\n"
      "  $ orient inverse --pose 1 2 3 0.7071067811865476 0 0 0.7071067811865476\n"
      "  -2 1 -3 0.7071067811865476 0 0 -0.7071067811865476\n");
  cmd->callback([cmd, opts, to, &ctx] {
    if (to->count() == 0) opts->to = opts->from;
    opts->common.explain = ctx.explain;
    ctx.status = run_inverse(*opts, command_values(*cmd));
  });
}

}  // namespace orient::cli
