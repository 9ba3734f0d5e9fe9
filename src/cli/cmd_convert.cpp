// convert --from R --to R, and the fixed names euler2quat, quat2mat, ... which are convert
// with --from and --to preset: one code path, decode then encode.
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/driver.hpp"
#include "cli/errors.hpp"
#include "cli/options.hpp"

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
  Mapping m;
  m.accepts = [from = o.from, &conv](std::size_t n) { return takes_count(from, n, conv); };
  m.expects = describe_values(o.from, conv);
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
  if (o.to == Rep::all) m.positional = m.layouts.front();  // every record labelled, named
  if (o.common.continuous) m.continuity.emplace(o.to, out_conv);
  m.scales = value_scales(o.to, out_conv, Scale{});  // (a translation is copied: exact)
  return run_mapping(o.common, args, m);
}

struct Alias {
  const char* name;
  Rep from;
  Rep to;
  const char* example;  // a lecture example and its exact output
};

constexpr Alias kAliases[] = {
    {"euler2quat", Rep::euler, Rep::quat,
     "  $ orient euler2quat 45 45 45\n"
     "  0.8446231986207332 0.1913417161825449 0.46193976625564337 0.1913417161825449\n"},
    {"euler2mat", Rep::euler, Rep::mat,
     "  $ orient euler2mat 0 0 90\n"
     "  0 -1 0 1 0 0 0 0 1\n"},
    {"quat2mat", Rep::quat, Rep::mat,
     "  $ orient quat2mat 0.7071067811865476 0 0 0.7071067811865476\n"
     "  0 -1 0 1 0 0 0 0 1\n"},
    {"quat2euler", Rep::quat, Rep::euler,
     "  $ orient quat2euler 0.8446231986207332 0.1913417161825449 0.46193976625564337 "
     "0.1913417161825449\n"
     "  45 45 45\n"},
    {"mat2quat", Rep::mat, Rep::quat,
     "  $ orient mat2quat 1 0 0  0 -1 0  0 0 -1\n"
     "  0 1 0 0\n"},
    {"mat2euler", Rep::mat, Rep::euler,
     "  $ orient mat2euler 0 -1 0  1 0 0  0 0 1\n"
     "  0 0 90\n"},
    {"axis2quat", Rep::axis, Rep::quat,
     "  $ orient axis2quat 1 0 0 45\n"
     "  0.9238795325112867 0.3826834323650898 0 0\n"},
    {"quat2axis", Rep::quat, Rep::axis,
     "  $ orient quat2axis 0 0 0 1\n"
     "  0 0 1 180\n"},
    {"quat2rotvec", Rep::quat, Rep::rotvec,
     "  $ orient quat2rotvec 0.7071067811865476 0 0 0.7071067811865476\n"
     "  0 0 1.5707963267948966\n"},
    {"euler2axis", Rep::euler, Rep::axis,
     "  $ orient euler2axis 0 0 90\n"
     "  0 0 1 90\n"},
    {"euler2rotvec", Rep::euler, Rep::rotvec,
     "  $ orient euler2rotvec 0 0 90\n"
     "  0 0 1.5707963267948966\n"},
    {"mat2axis", Rep::mat, Rep::axis,
     "  $ orient mat2axis 0 -1 0  1 0 0  0 0 1\n"
     "  0 0 1 90\n"},
    {"mat2rotvec", Rep::mat, Rep::rotvec,
     "  $ orient mat2rotvec 0 -1 0  1 0 0  0 0 1\n"
     "  0 0 1.5707963267948966\n"},
    {"axis2euler", Rep::axis, Rep::euler,
     "  $ orient axis2euler 0 0 1 90\n"
     "  0 0 90\n"},
    {"axis2mat", Rep::axis, Rep::mat,
     "  $ orient axis2mat 0 0 1 90\n"
     "  0 -1 0 1 0 0 0 0 1\n"},
    {"axis2rotvec", Rep::axis, Rep::rotvec,
     "  $ orient axis2rotvec 0 0 1 90\n"
     "  0 0 1.5707963267948966\n"},
    {"rotvec2quat", Rep::rotvec, Rep::quat,
     "  $ orient rotvec2quat 0 0 1.5707963267948966\n"
     "  0.7071067811865476 0 0 0.7071067811865475\n"},
    {"rotvec2euler", Rep::rotvec, Rep::euler,
     "  $ orient rotvec2euler 0 0 1.5707963267948966\n"
     "  0 0 90\n"},
    {"rotvec2mat", Rep::rotvec, Rep::mat,
     "  $ orient rotvec2mat --precision 3 0 0 1.5707963267948966\n"
     "  0.000 -1.000 0.000 1.000 0.000 0.000 0.000 0.000 1.000\n"},
    {"rotvec2axis", Rep::rotvec, Rep::axis,
     "  $ orient rotvec2axis 0 0 1.5707963267948966\n"
     "  0 0 1 90\n"},
};

std::string values_help(Rep from) {
  return "Values: " + describe_values(from, Convention{}) +
         " on the command line, or records on standard input (one per line).\n";
}

}  // namespace

void setup_convert(CLI::App& app, int& status) {
  auto add = [&app, &status](const std::string& name, const std::string& summary, Rep from,
                             Rep to, bool choose_reps, const std::string& footer) {
    auto opts = std::make_shared<ConvertOptions>();
    opts->from = from;
    opts->to = to;
    CLI::App* cmd = app.add_subcommand(name, summary);
    cmd->allow_extras();
    if (choose_reps) {
      add_rep_option(*cmd, "--from", opts->from,
                     "Representation read: euler quat mat axis rotvec (default quat)");
      add_rep_option(*cmd, "--to", opts->to,
                     "Representation written: euler quat mat axis rotvec, or all (default quat)",
                     true);
    }
    add_common_options(*cmd, opts->common);
    cmd->footer(footer);
    cmd->callback([cmd, opts, &status] { status = run_convert(*opts, cmd->remaining()); });
  };

  add("convert", "Convert between any two representations (every <a>2<b> is convert)",
      Rep::quat, Rep::quat, true,
      "Values: as --from says: euler 3 angles, quat w x y z, mat 9 or 16 entries, axis "
      "ax ay az angle, rotvec rx ry rz.\n\nExample:\n"
      "  $ orient convert --from axis --to rotvec 0 0 1 90\n"
      "  0 0 1.5707963267948966\n");
  for (const Alias& a : kAliases) {
    const std::string summary = "Convert " + std::string(rep_name(a.from)) + " to " +
                                std::string(rep_name(a.to)) + " (convert --from " +
                                std::string(rep_name(a.from)) + " --to " +
                                std::string(rep_name(a.to)) + ")";
    add(a.name, summary, a.from, a.to, false,
        values_help(a.from) + "\nExample:\n" + a.example);
    app.get_subcommand(a.name)->group("");  // listed together in orient --help's footer
  }
}

}  // namespace orient::cli
