// align: the rotation R minimising sum w |b - R a|^2 over pairs of vectors (Kabsch, by
// Horn's quaternion method; as scipy's Rotation.align_vectors(b, a)), and the RMS
// residual. With fewer than two independent pairs the rotation is not unique: the smallest
// one taking a to b is written (three.js's setFromUnitVectors), with a warning.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "core/average.hpp"
#include "core/errors.hpp"

namespace orient::cli {

namespace {

struct AlignOptions {
  CommonOptions common;
  Rep to = Rep::quat;
  std::string weights;
};

int run_align(const AlignOptions& o, const std::vector<std::string>& args) {
  const Convention out_conv = o.common.output_convention();
  const bool weighted = !o.weights.empty();
  VectorAlign align;
  Flow flow;
  const std::size_t per = weighted ? 7 : 6;
  flow.accepts = [&](std::size_t n, bool command_line) { return command_line ? n % 6 == 0 && n > 0 : n == per; };
  flow.expects = std::string(weighted ? "a weight, then " : "") + "ax ay az bx by bz per record";
  flow.record = [&](const io::Record& in, Sink&, Notes&) {
    const std::span<const double> v = in.values;
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (!std::isfinite(v[k])) throw InvalidValue("not a finite number", static_cast<int>(k));
    }
    // A pair, its weight w: a zero vector has no direction to align.
    double w = 1;
    auto add = [&](std::span<const double> p, std::size_t at) {
      const Vec3 a(p[0], p[1], p[2]), b(p[3], p[4], p[5]);
      if (a == Vec3(0.0)) throw InvalidValue("a is the zero vector: it has no direction to align", static_cast<int>(at));
      if (b == Vec3(0.0)) throw InvalidValue("b is the zero vector: it has no direction to align", static_cast<int>(at + 3));
      align.add(a, b, w);
    };
    if (in.line == 0) {
      for (std::size_t at = 0; at < v.size(); at += 6) add(v.subspan(at, 6), at);
      return;
    }
    const std::size_t f = weighted ? 1 : 0;
    w = weighted ? v[0] : 1;
    if (!(w >= 0) || !std::isfinite(w)) throw InvalidValue("a weight must be finite and 0 or more", 0);
    add(v.subspan(f), f);
  };
  std::vector<std::string> out_names = field_names(o.to, out_conv, output_count(o.to, out_conv));
  out_names.push_back("rms");
  flow.aggregate = true;
  flow.end = [&](Sink& out) {
    if (align.empty()) throw InvalidValue("no vector pairs to align");
    if (!align.unique()) {
      std::fprintf(stderr, "orient: warning: fewer than two independent pairs: the rotation is not unique; the "
                           "smallest one taking the first a to the first b is written\n");
    }
    const UnitQuat r = align.rotation();
    std::vector<double> values;
    Notes notes;
    encode(o.to, r, out_conv, values, notes);
    values.push_back(align.rms(r));
    io::Record shape;
    out.emit(shape, values);
  };
  std::vector<io::Family> in;
  if (weighted) in.push_back(io::Family::named(o.weights));
  in.push_back(io::Family{{{"ax", "ay", "az"}}, io::Family::Role::value});
  in.push_back(io::Family{{{"bx", "by", "bz"}}, io::Family::Role::value});
  flow.layouts.push_back(io::Layout::flat(std::move(in), {io::OutNames{{out_names}, -1}}));
  flow.scales = value_scales(o.to, out_conv);
  flow.scales.push_back(Scale{Scale::Kind::own, 0.0});  // the residual
  return run_flow(o.common, args, flow);
}

}  // namespace

void setup_align(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<AlignOptions>();
  CLI::App* cmd = app.add_subcommand("align", "The rotation taking vectors a onto vectors b (Kabsch), and the RMS residual");
  cmd->allow_extras();
  add_rep_option(*cmd, "--to", opts->to, "Representation written (default quat)");
  cmd->add_option("--weights", opts->weights, "The field holding each pair's weight (by name)")->type_name("NAME");
  add_options(*cmd, opts->common, kConventions | kOutputConventions | kOutputFrame | kRecordsIn | kRecordsOut | kErrors);
  cmd->footer(
      "Values: pairs of vectors, ax ay az bx by bz (a record each, or several on the command\n"
      "line). Written: the rotation R minimising sum w |b - R a|^2, then the RMS residual.\n\n"
      "Example (x to y and y to -x: 90 degrees about z):\n"
      "  $ orient align --to euler 1 0 0 0 1 0  0 1 0 -1 0 0\n"
      "  0 0 90 0\n");
  cmd->callback([cmd, opts, &ctx] { ctx.status = run_align(*opts, command_values(*cmd)); });
}

}  // namespace orient::cli
