// lookat DIR [UP]: the rotation pointing the object's forward axis along DIR and its up
// axis as near UP as it can be, per record of direction (and up) fields.
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "core/errors.hpp"
#include "core/look_at.hpp"

namespace orient::cli {

namespace {

struct LookAtOptions {
  CommonOptions common;
  Rep to = Rep::quat;
  std::string forward_axis;  // in the input's frame; default: its forward
  std::string up_axis;       // default: its up
};

int run_lookat(const LookAtOptions& o, const std::vector<std::string>& args) {
  const Convention conv = o.common.convention();
  const Convention out_conv = o.common.output_convention();
  // Everything in the reference frame RFU (the input's frame M maps vectors there), where
  // forward is +y and up +z: a frame's own forward and up, which the options may change.
  const Mat3 m = conv.frame ? conv.frame->to_reference : Mat3(1.0);
  const Vec3 forward = o.forward_axis.empty() ? Vec3(0, 1, 0) : m * parse_axis("--forward-axis", o.forward_axis, false);
  const Vec3 up = o.up_axis.empty() ? Vec3(0, 0, 1) : m * parse_axis("--up-axis", o.up_axis, false);
  if (glm::dot(forward, up) != 0) {
    throw UsageError("--forward-axis and --up-axis are one axis: give two perpendicular ones");
  }
  const Vec3 world_up(0, 0, 1);  // the frame's up, the default UP
  Flow m_;
  m_.accepts = [](std::size_t n, bool) { return n == 3 || n == 6; };
  m_.expects = "a direction (3 values), or a direction and an up vector (6)";
  m_.map = [&](std::span<const double> in, std::vector<double>& out, Notes& notes) {
    for (std::size_t n = 0; n < in.size(); ++n) {
      if (!std::isfinite(in[n])) throw InvalidValue("not a finite number", static_cast<int>(n));
    }
    const Vec3 dir = m * Vec3(in[0], in[1], in[2]);
    const Vec3 hint = in.size() == 6 ? m * Vec3(in[3], in[4], in[5]) : world_up;
    const LookAt l = look_at(dir, hint, forward, up);
    if (l.parallel) {
      notes.caveat = "the direction is parallel to up, which leaves the turn about it open: "
                     "the shortest turn from forward to the direction is taken";
    }
    encode(o.to, l.q, out_conv, out, notes);
  };
  // Named records: the direction's fields, and the up vector's when there.
  const io::Family direction{{{"dx", "dy", "dz"}, {"dir_x", "dir_y", "dir_z"}, {"direction_x", "direction_y", "direction_z"}},
                             io::Family::Role::value};
  const io::Family up_fields{{{"ux", "uy", "uz"}, {"up_x", "up_y", "up_z"}}, io::Family::Role::value};
  m_.layouts.push_back(io::Layout::flat({direction, up_fields}, rotation_outs(o.to, out_conv, -1, -1)));
  m_.layouts.push_back(io::Layout::flat({direction}, rotation_outs(o.to, out_conv, -1, -1)));
  if (o.to == Rep::all) {
    const std::vector<io::Part> parts = all_parts(out_conv);
    for (io::Layout& l : m_.layouts) l.parts = parts;
    m_.positional = m_.layouts.front();
  }
  if (o.common.continuous) m_.continuity.emplace(o.to, out_conv);
  m_.scales = value_scales(o.to, out_conv, Scale{});
  return run_flow(o.common, args, m_);
}

}  // namespace

void setup_lookat(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<LookAtOptions>();
  CLI::App* cmd = app.add_subcommand("lookat", "The rotation that points forward along a direction, up as near UP as it can");
  cmd->allow_extras();
  add_rep_option(*cmd, "--to", opts->to, "Representation written (default quat)", true);
  cmd->add_option("--forward-axis", opts->forward_axis,
                  "The object's axis to point along the direction: +x -x +y -y +z -z (default: the frame's "
                  "forward, +y without one)")
      ->type_name("AXIS");
  cmd->add_option("--up-axis", opts->up_axis,
                  "The object's axis to turn toward UP (default: the frame's up, +z without one)")
      ->type_name("AXIS");
  add_options(*cmd, opts->common,
              kConventions | kOutputConventions | kOutputFrame | kRecordsIn | kRecordsOut | kErrors | kContinuity);
  cmd->footer(
      "Values: a direction DX DY DZ, then optionally an up vector UX UY UZ (default: the frame's\n"
      "up), in the input's frame (--frame, --preset: an asset's front, ROS's FLU along +x with\n"
      "+z up, glTF's, three.js's Object3D and Godot's LUF along +z with +y up, Unity's RUF along\n"
      "+z, Blender's LBU along -y with +z up; a camera of OpenGL, three.js, glTF or Godot looks\n"
      "along -z: --frame RUB or --forward-axis -z; without a frame, RFU: +y forward, +z up).\n"
      "Records: fields\n"
      "dx dy dz (dir_x ..., direction_x ...) and ux uy uz (up_x ...). When the direction is\n"
      "parallel to up, the shortest turn from forward to it is taken, with a warning.\n\n"
      "Example (ROS: look left, +y):\n"
      "  $ orient lookat --preset ros 0 1 0\n"
      "  0 0 0.7071067811865475 0.7071067811865476\n");
  cmd->callback([cmd, opts, &ctx] { ctx.status = run_lookat(*opts, command_values(*cmd)); });
}

}  // namespace orient::cli
