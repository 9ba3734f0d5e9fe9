// One setup function per command file (CLI11's examples/subcom_in_files). Each adds its
// subcommand to `app`; when that subcommand runs, its exit status is stored in `status`.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace orient::cli {

/// What every command's callback shares with the top of the program.
struct Context {
  int status = 0;        // the exit status of the command run
  bool explain = false;  // orient explain COMMAND ...: its worked steps, then its output
  std::string only;      // the command named on the command line: the only one registered
                         // (empty: every command, for help, completions and unknown names)
  bool wants(const std::string& name) const { return only.empty() || only == name; }
};

void setup_convert(CLI::App& app, Context& ctx);  // convert and every <a>2<b>
void setup_compose(CLI::App& app, Context& ctx);
void setup_rotate(CLI::App& app, Context& ctx);
void setup_interp(CLI::App& app, Context& ctx);
void setup_check(CLI::App& app, Context& ctx);     // check and identify
void setup_identify(CLI::App& app, Context& ctx);
void setup_explain(CLI::App& app, Context& ctx);
void setup_presets(CLI::App& app, Context& ctx);
void setup_inverse(CLI::App& app, Context& ctx);
void setup_distance(CLI::App& app, Context& ctx);
void setup_random(CLI::App& app, Context& ctx);
void setup_mean(CLI::App& app, Context& ctx);
void setup_delta(CLI::App& app, Context& ctx);
void setup_align(CLI::App& app, Context& ctx);
void setup_swing_twist(CLI::App& app, Context& ctx);
void setup_lookat(CLI::App& app, Context& ctx);
void setup_completions(CLI::App& app, Context& ctx);  // (after every other command)

}  // namespace orient::cli
