// presets [NAME]: the tool conventions --preset and --to-preset name, what each sets, and
// where it is confirmed. The table is core/preset.cpp's; this only prints it.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/errors.hpp"
#include "cli/files.hpp"
#include "core/preset.hpp"

namespace orient::cli {

namespace {

std::string text(const Preset& p) {
  std::string s(p.name);
  s.resize(std::max<std::size_t>(s.size() + 1, 11), ' ');
  s.append(p.tool).append("\n           sets: ").append(describe_preset(p));
  if (!p.angle_unit.empty()) s.append("\n           angles: ").append(p.angle_unit).append(" (orient: degrees unless --radians)");
  s.append("\n           source: ").append(p.source).append("\n");
  return s;
}

}  // namespace

void setup_presets(CLI::App& app, Context& ctx) {
  auto name = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("presets", "List the tool conventions of --preset and --to-preset");
  cmd->add_option("name", *name, "Show only this preset")->type_name("NAME");
  cmd->footer(
      "A preset sets what its tool has: the Euler sequence and how the angles are listed and\n"
      "named, the quaternion order, the matrix layout, the coordinate frame. Any flag given\n"
      "with it overrides it; --to-preset sets the output's, and --to- flags override that.\n"
      "Unreal is left out: its rotator negates pitch and roll (see orient(1)).");
  cmd->callback([name, &ctx] {
    std::string out;
    if (!name->empty()) {
      const Preset* p = find_preset(*name);
      if (p == nullptr) throw UsageError("no preset " + *name + " (orient presets lists them)");
      out = text(*p);
    } else {
      for (const Preset& p : presets()) out += text(p);
    }
    write_text("", out);  // (a full disk: IoError, status 4, with its message)
    ctx.status = kSuccess;
  });
}

}  // namespace orient::cli
