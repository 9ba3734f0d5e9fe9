// mean: the average rotation of every record of a stream (Markley's eigenvector method, as
// scipy's Rotation.mean), weighted by --weights; with --pose, the translations' weighted
// mean too. Constant memory: a 4x4 accumulator.
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "core/average.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"

namespace orient::cli {

namespace {

struct MeanOptions {
  CommonOptions common;
  Rep from = Rep::quat;
  Rep to = Rep::quat;  // default: the --from
  std::string weights;  // --weights NAME or N: each record's weight
};

int run_mean(const MeanOptions& o, const std::vector<std::string>& args) {
  const Convention conv = o.common.convention();
  const Convention out_conv = o.common.output_convention();
  const bool weighted = !o.weights.empty();
  QuatMean mean;
  const io::Layout* layout = nullptr;
  std::size_t weight_position = 0;  // --weights N: a 1-based position
  if (weighted && o.weights.find_first_not_of("0123456789") == std::string::npos) {
    weight_position = static_cast<std::size_t>(std::stoul(o.weights));
    if (weight_position == 0) throw UsageError("--weights 0: positions count from 1");
  }
  Flow flow;
  flow.accepts = [&](std::size_t n, bool command_line) {
    return takes_count(o.from, command_line ? n : n - (weighted ? 1 : 0), conv) || (command_line && n > 0);
  };
  flow.expects = (weighted ? "a weight, then " : "") + describe_values(o.from, conv) + " per record";
  flow.record = [&](const io::Record& in, Sink&, Notes& notes) {
    std::span<const double> v = in.values;
    if (in.line == 0) {  // several rotations on the command line, one after another
      const std::size_t c = value_counts(o.from, conv).front();
      if (v.size() % c != 0) throw InvalidValue("expected rotations of " + describe_values(o.from, conv));
      for (std::size_t at = 0; at < v.size(); at += c) {
        const Pose p = decode_pose(o.from, v.subspan(at, c), conv, notes);
        mean.add(p.q, 1, p.t);
      }
      return;
    }
    double w = 1;
    if (weighted) {  // the weight first (the reader puts it there), then the rotation
      w = v[0];
      if (!(w >= 0) || !std::isfinite(w)) {
        throw InvalidValue("a weight must be 0 or more, not " + std::to_string(w), 0);
      }
      v = v.subspan(1);
    }
    Pose p;
    try {
      p = decode_pose(o.from, v, conv, notes);
    } catch (const InvalidValue& e) {  // (its index in the whole record)
      rethrow_at(e, weighted ? 1 : 0);
    }
    mean.add(p.q, w, p.t);
    layout = in.layout;
  };
  flow.aggregate = true;
  flow.end = [&](Sink& out) {
    if (mean.empty()) throw InvalidValue("no rotations (or only weights of 0) to average");
    if (mean.definiteness() < kMeanUndetermined) {
      std::fprintf(stderr, "orient: warning: the mean is not determined: two rotations are equally the mean\n");
    }
    std::vector<double> values;
    Notes notes;
    const Pose p{mean.mean(), mean.translation()};
    encode_pose(o.to, p, out_conv, values, notes);
    io::Record shape;
    shape.layout = layout;
    out.emit(shape, values);
  };
  // Named records: the rotation's fields, and the weight's when --weights names one.
  if (weighted && weight_position == 0) refuse_rotation_field("--weights", o.weights, o.from, conv);
  for (std::size_t count : value_counts(o.from, conv)) {
    std::vector<io::Family> in;
    if (weighted) {
      in.push_back(io::Family::named(o.weights));
      in.back().position = weight_position;  // (a position under a header names that field)
    }
    for (io::Family& f : rotation_families(o.from, conv, count)) in.push_back(std::move(f));
    const int rotation = static_cast<int>(in.size()) - 1;
    flow.layouts.push_back(io::Layout::flat(std::move(in), rotation_outs(o.to, out_conv, rotation - 1, rotation)));
  }
  flow.hints = rotation_hints(o.from, conv);
  flow.lead = weight_position;
  flow.lead_flag = "--weights " + o.weights;
  flow.scales = value_scales(o.to, out_conv);
  CommonOptions common = o.common;
  if (weighted && !common.columns.empty()) common.columns.front().insert(0, o.weights + ",");
  return run_flow(common, args, flow);
}

}  // namespace

void setup_mean(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<MeanOptions>();
  CLI::App* cmd = app.add_subcommand("mean", "The average rotation of a stream (Markley's method, as scipy's mean)");
  cmd->allow_extras();
  add_rep_option(*cmd, "--from", opts->from, "Representation read (default quat)");
  CLI::Option* to = add_rep_option(*cmd, "--to", opts->to, "Representation written (default: the --from)");
  cmd->add_option("--weights", opts->weights, "The field holding each record's weight: a name, or a 1-based position")
      ->type_name("NAME|N");
  add_options(*cmd, opts->common, kConventions | kOutputConventions | kOutputFrame | kPose | kRecordsIn | kRecordsOut | kErrors | kStrict);
  cmd->footer(
      "Values: rotations, one a record (or several on the command line). The mean is the\n"
      "rotation whose quaternion maximises sum w (q . q_i)^2: the largest eigenvector of\n"
      "sum w q_i q_i^T, so the signs of the inputs do not matter. One record is written.\n\n"
      "Example (30 and 90 degrees about z: 60):\n"
      "  $ orient mean --from euler --precision 3 0 0 30  0 0 90\n"
      "  0.000 0.000 60.000\n");
  cmd->callback([cmd, opts, to, &ctx] {
    if (to->count() == 0) opts->to = opts->from;
    ctx.status = run_mean(*opts, command_values(*cmd));
  });
}

}  // namespace orient::cli
