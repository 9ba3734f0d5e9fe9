// convert --from R --to R, and the fixed names euler2quat, quat2mat, ... which are convert
// with --from and --to preset: one code path, decode then encode.
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "cli/explain.hpp"
#include "cli/options.hpp"
#include "io/number.hpp"

namespace orient::cli {

namespace {

struct ConvertOptions {
  CommonOptions common;
  Rep from = Rep::quat;
  Rep to = Rep::quat;
};

int run_convert(const ConvertOptions& o, const std::vector<std::string>& args) {
  const Convention conv = o.common.convention();
  const Convention out_conv = o.common.output_convention();
  Flow m;
  m.accepts = [from = o.from, &conv](std::size_t n, bool) { return takes_count(from, n, conv); };
  m.expects = describe_values(o.from, conv);
  if (!conv.pose) m.pose_takes = [&](std::size_t n) { Convention p = conv; p.pose = true; return takes_count(o.from, n, p); };
  if (conv.pose) {
    m.map = [&o, &conv, &out_conv](std::span<const double> in, std::vector<double>& out, Notes& notes) {
      encode_pose(o.to, decode_pose(o.from, in, conv, notes), out_conv, out, notes);
    };
  } else {
    m.map = [&o, &conv, &out_conv](std::span<const double> in, std::vector<double>& out, Notes& notes) {
      encode(o.to, decode(o.from, in, conv, notes), out_conv, out, notes);
    };
  }
  m.layouts = rotation_layouts(o.from, o.to, conv, out_conv);
  m.hints = rotation_hints(o.from, conv);
  if (o.to == Rep::all) m.positional = m.layouts.front();  // every record labelled, named
  if (o.common.continuous) m.continuity.emplace(o.to, out_conv);
  m.scales = value_scales(o.to, out_conv, Scale{});  // (a translation is copied: exact)
  m.explain = [&](std::span<const double> v) { return explain_conversion(o.from, o.to, {o.common, conv, out_conv}, v); };
  return run_flow(o.common, args, m);
}

// The help's example of A2B: 90 degrees about z read as A, with what orient writes for it
// (computed when the help is shown, so it is what this build prints).
std::string example(Rep from, Rep to) {
  const RepInfo& a = info(from);
  const Convention conv;
  Notes notes;
  std::vector<double> in = parse_values("example", std::string(a.example)), out;
  encode(to, decode(from, in, conv, notes), conv, out, notes);
  io::Cleaner(value_scales(to, conv, Scale{})).apply(out);
  std::string line;
  for (double v : out) {
    if (!line.empty()) line += ' ';
    io::append_number(line, v);
  }
  return "Values: " + a.describe(conv) + " on the command line, or records on standard input (one per line).\n"
         "\nExample (90 degrees about z):\n  $ orient " + std::string(a.name) + "2" + std::string(info(to).name) + " " +
         std::string(a.example) + "\n  " + line + "\n";
}

}  // namespace

void setup_convert(CLI::App& app, Context& ctx) {
  auto add = [&app, &ctx](const std::string& name, const std::string& summary, Rep from,
                             Rep to, bool choose_reps, const std::string& footer) {
    auto opts = std::make_shared<ConvertOptions>();
    opts->from = from;
    opts->to = to;
    CLI::App* cmd = app.add_subcommand(name, summary);
    cmd->allow_extras();
    if (choose_reps) {
      add_rep_option(*cmd, "--from", opts->from,
                     "Representation read (default quat)");
      add_rep_option(*cmd, "--to", opts->to,
                     "Representation written (default quat)",
                     true);
    }
    add_options(*cmd, opts->common, kRotationStream);
    if (!footer.empty()) cmd->footer(footer);
    cmd->callback([cmd, opts, &ctx] {
      opts->common.explain = ctx.explain;
      ctx.status = run_convert(*opts, command_values(*cmd));
    });
  };

  std::string values = "Values: as --from says:";
  for (const RepInfo& r : readable_reps()) {
    values += std::string(&r == readable_reps().data() ? " " : ", ") + std::string(r.name) + " " + r.describe(Convention{});
  }
  if (ctx.wants("convert")) add("convert", "Convert between any two representations (every <a>2<b> is convert)",
      Rep::quat, Rep::quat, true,
      values + ".\n\nExample:\n"
      "  $ orient convert --from axis --to rotvec 0 0 1 90\n"
      "  0 0 1.5707963267948966\n");
  for (const RepInfo& from : readable_reps()) {
    for (const RepInfo& to : readable_reps()) {
      if (from.rep == to.rep) continue;
      const std::string name = std::string(from.name) + "2" + std::string(to.name);
      if (!ctx.wants(name)) continue;
      add(name, "Convert " + std::string(from.name) + " to " + std::string(to.name) + " (convert --from " +
                    std::string(from.name) + " --to " + std::string(to.name) + ")",
          from.rep, to.rep, false, {});
      CLI::App* cmd = app.get_subcommand(name);
      cmd->footer([f = from.rep, t = to.rep] { return example(f, t); });
      cmd->group("");  // listed together in orient --help's footer
    }
  }
}

}  // namespace orient::cli
