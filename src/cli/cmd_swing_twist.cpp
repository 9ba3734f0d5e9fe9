// swing-twist --axis A: each rotation as a swing (about an axis perpendicular to A)
// after a twist about A, R = swing twist; or, with --to-twist-angle, the twist's angle.
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "cli/explain.hpp"
#include "core/constants.hpp"
#include "core/frame.hpp"
#include "core/quaternion.hpp"

namespace orient::cli {

namespace {

struct SwingTwistOptions {
  CommonOptions common;
  Rep from = Rep::quat;
  Rep to = Rep::quat;  // default: the --from
  std::string axis;
  bool twist_angle = false;
};

int run_swing_twist(const SwingTwistOptions& o, const std::vector<std::string>& args) {
  const Convention conv = o.common.convention();
  const Convention out_conv = o.common.output_convention();
  if (o.to == Rep::all) throw UsageError("--to all: swing-twist writes two rotations; give one representation");
  // The axis is given in the input's frame; rotations are decoded into the reference frame,
  // where an axis of rotation is P a (the frame's proper part, as for the quaternion's v).
  Vec3 axis = parse_axis("--axis", o.axis, true);
  if (conv.frame) axis = conv.frame->proper * axis;
  const double unit = out_conv.unit == AngleUnit::degrees ? 180 / kPi : 1;
  Flow m;
  m.accepts = [&](std::size_t n, bool) { return takes_count(o.from, n, conv); };
  m.expects = describe_values(o.from, conv);
  m.map = [&](std::span<const double> in, std::vector<double>& out, Notes& notes) {
    const SwingTwist st = swing_twist(decode(o.from, in, conv, notes), axis);
    if (st.singular) {
      notes.caveat = "the swing is a half turn, so every twist fits: the twist is the identity and the swing the rotation";
    }
    if (o.twist_angle) {
      out.push_back(st.angle * unit);
      return;
    }
    encode(o.to, st.swing, out_conv, out, notes);
    encode(o.to, st.twist, out_conv, out, notes);
  };
  // Named records: the rotation's fields; written as swing_ and twist_ before each of
  // orient's names of the output's representation (under the input's prefix), in JSON and
  // text as two members or lines.
  const std::size_t count = output_count(o.to, out_conv);
  auto prefixed = [&](const std::string& prefix) {
    std::vector<std::string> names = field_names(o.to, out_conv, count);
    for (std::string& n : names) n.insert(0, prefix);
    return std::vector<std::vector<std::string>>{names};
  };
  const std::string label = info(o.to).label(out_conv);
  const std::vector<io::Part> parts = {{"swing", count, nested_rows(o.to, out_conv), "swing, " + label},
                                       {"twist", count, nested_rows(o.to, out_conv), "twist, " + label}};
  for (std::size_t n : value_counts(o.from, conv)) {
    if (o.twist_angle) {
      m.layouts.push_back(io::Layout::flat(rotation_families(o.from, conv, n), {io::OutNames{{{"twist_angle"}}, -1}}));
      continue;
    }
    io::Layout l = io::Layout::flat(rotation_families(o.from, conv, n),
                                    {io::OutNames{prefixed("swing_"), 0}, io::OutNames{prefixed("twist_"), 0}});
    l.parts = parts;
    m.layouts.push_back(std::move(l));
  }
  if (!o.twist_angle) m.positional = m.layouts.front();
  m.hints = rotation_hints(o.from, conv);
  if (o.twist_angle) {
    m.scales = {Scale{Scale::Kind::fixed, half_turn(out_conv.unit)}};
  } else {
    m.scales = value_scales(o.to, out_conv, Scale{});
    const std::vector<Scale> twice = m.scales;
    m.scales.insert(m.scales.end(), twice.begin(), twice.end());
  }
  m.explain = [&](std::span<const double> v) {
    return explain_swing_twist(o.from, o.to, {o.common, conv, out_conv}, v, axis, o.twist_angle);
  };
  return run_flow(o.common, args, m);
}

}  // namespace

void setup_swing_twist(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<SwingTwistOptions>();
  CLI::App* cmd = app.add_subcommand("swing-twist", "Split rotations into a swing and a twist about an axis");
  cmd->allow_extras();
  add_rep_option(*cmd, "--from", opts->from, "Representation read (default quat)");
  CLI::Option* to = add_rep_option(*cmd, "--to", opts->to, "Representation of the swing and the twist (default: the --from)");
  cmd->add_option("--axis", opts->axis, "The twist axis: x, y, z (-x ...) or three numbers (\"0 0 1\", 0,0,1)")
      ->type_name("AXIS")
      ->required();
  cmd->add_flag("--to-twist-angle", opts->twist_angle,
                "Write only the twist's signed angle about the axis, in [-180, 180] (degrees; --radians)");
  add_options(*cmd, opts->common, kConventions | kOutputConventions | kOutputFrame | kRecordsIn | kRecordsOut | kErrors | kStrict);
  cmd->footer(
      "Values: one rotation as --from says. R = swing twist: the twist turns about the axis,\n"
      "then the swing about an axis perpendicular to it. With q taken as w >= 0 the twist\n"
      "is (w, (v.a) a) normalised, its angle 2 atan2(v.a, w), and the swing q twist^-1\n"
      "(w >= 0), as Blender's to_swing_twist and Unreal's ToSwingTwist. When the swing is a\n"
      "half turn every twist fits: the twist is then the identity, with a warning.\n\n"
      "Example (120 degrees about (1, 1, 1): a quarter turn about z, then one about y):\n"
      "  $ orient swing-twist --axis z 0.5 0.5 0.5 0.5\n"
      "  swing, quaternion (w x y z): 0.7071067811865475 0 0.7071067811865475 0\n"
      "  twist, quaternion (w x y z): 0.7071067811865475 0 0 0.7071067811865475\n");
  cmd->callback([cmd, opts, to, &ctx] {
    if (to->count() == 0) opts->to = opts->from;
    opts->common.explain = ctx.explain;
    ctx.status = run_swing_twist(*opts, command_values(*cmd));
  });
}

}  // namespace orient::cli
