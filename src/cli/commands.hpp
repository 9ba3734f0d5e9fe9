// One setup function per command file (CLI11's examples/subcom_in_files). Each adds its
// subcommand to `app`; when that subcommand runs, its exit status is stored in `status`.
#pragma once

#include <CLI/CLI.hpp>

namespace orient::cli {

void setup_convert(CLI::App& app, int& status);  // convert and every <a>2<b>
void setup_compose(CLI::App& app, int& status);
void setup_rotate(CLI::App& app, int& status);
void setup_interp(CLI::App& app, int& status);
void setup_check(CLI::App& app, int& status);     // check and identify
void setup_identify(CLI::App& app, int& status);
void setup_explain(CLI::App& app, int& status);
void setup_presets(CLI::App& app, int& status);
void setup_inverse(CLI::App& app, int& status);
void setup_distance(CLI::App& app, int& status);
void setup_random(CLI::App& app, int& status);
void setup_mean(CLI::App& app, int& status);
void setup_align(CLI::App& app, int& status);
void setup_completions(CLI::App& app, int& status);  // (after every other command)

}  // namespace orient::cli
