// The top of the program: global options, dispatch, and the one place where errors become
// messages and exit statuses.
#include "cli/app.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/errors.hpp"
#include "cli/files.hpp"
#include "cli/options.hpp"
#include "core/representation.hpp"
#include "io/errors.hpp"

namespace orient::cli {

namespace {

// The program's description: what it does, and the representations from their table.
std::string description() {
  std::string titles;
  const std::span<const RepInfo> read = readable_reps();
  for (std::size_t k = 0; k < read.size(); ++k) {
    titles.append(k == 0 ? "" : k + 1 == read.size() ? " and " : ", ").append(read[k].title);
  }
  return "orient: convert, compose, apply, interpolate and check 3D rotations:\n" + titles +
         " (Euler angles in 12 sequences, intrinsic and extrinsic); values on the command line or "
         "records on standard input.";
}

constexpr const char* kFooter =
    "Conventions: quaternions w x y z; matrices row-major acting on column vectors\n"
    "(p' = M p); Euler --order xyz means R = Rz Ry Rx with angles given x y z; degrees\n"
    "unless --radians. Every command that reads rotations takes the same convention flags.\n\n"
    "Examples:\n"
    "  orient euler2quat 45 45 45\n"
    "  orient quat2mat --4x4 0.9238795325112867 0.3826834323650898 0 0\n"
    "  orient compose 0 1 0 0  0 0 1 0\n"
    "  orient interp --from euler 0 0 0  90 90 0 --at 0.5\n"
    "  orient check --from euler --given quat 45 45 45  0.845 0.191 0.462 0.191\n\n";

constexpr const char* kFooterEnd =
    "Run 'orient COMMAND --help' (or 'orient help COMMAND') for the values and options of a command.\n"
    "Exit status: 0 success, 1 check mismatch, 2 usage, 3 invalid input, 4 I/O failure,\n"
    "5 internal error.";

// The footer: examples, then the <a>2<b> commands from the table of representations.
std::string footer() {
  std::string names, words;
  for (const RepInfo& r : readable_reps()) names.append(names.empty() ? "" : " ").append(r.name);
  std::string s = kFooter;
  s += "Conversions, each convert --from A --to B, for A and B of " + names + ":\n";
  std::string line = " ";
  for (const RepInfo& a : readable_reps()) {
    for (const RepInfo& b : readable_reps()) {
      if (a.rep == b.rep) continue;
      const std::string name = std::string(a.name) + "2" + std::string(b.name);
      if (line.size() + 1 + name.size() > 80) {
        s += line + "\n";
        line = " ";
      }
      line += " " + name;
    }
  }
  return s + line + "\n\n" + kFooterEnd;
}

// Help or the version written to standard output: 0, or 4 when it cannot be written.
int written(const std::string& text) {
  try {
    write_text("", text);
    return kSuccess;
  } catch (const io::BrokenPipe&) {
    return kSuccess;
  } catch (const io::IoError& e) {
    std::fprintf(stderr, "orient: %s\n", e.what());
    return kIoFailure;
  }
}

int usage_error(const std::string& what, const std::string& command) {
  std::fprintf(stderr, "orient: %s\nTry 'orient %s--help'.\n", what.c_str(),
               command.empty() ? "" : (command + " ").c_str());
  return kUsage;
}

// The commands, each with the names it registers: its own, and for convert every <a>2<b>.
struct Command {
  std::string_view name;
  void (*setup)(CLI::App&, Context&);
  bool explained = false;  // orient explain takes it (its flow writes its steps)
  bool named(std::string_view n) const {
    if (n == name) return true;
    if (name != "convert") return false;
    for (const RepInfo& a : readable_reps()) {
      for (const RepInfo& b : readable_reps()) {
        if (a.rep != b.rep && n.size() == a.name.size() + 1 + b.name.size() && n.starts_with(a.name) &&
            n[a.name.size()] == '2' && n.ends_with(b.name)) {
          return true;
        }
      }
    }
    return false;
  }
};
// Every command: one row (its name, its file's setup, whether explain takes it).
constexpr Command kCommands[] = {
    {"convert", setup_convert, true},
    {"compose", setup_compose, true},
    {"inverse", setup_inverse, true},
    {"rotate", setup_rotate, true},
    {"interp", setup_interp, true},
    {"check", setup_check, true},
    {"identify", setup_identify},
    {"explain", setup_explain},
    {"presets", setup_presets},
    {"mean", setup_mean},
    {"delta", setup_delta},
    {"align", setup_align},
    {"distance", setup_distance},
    {"swing-twist", setup_swing_twist, true},
    {"lookat", setup_lookat},
    {"random", setup_random},
    {"completions", setup_completions},
};

bool is_command(std::string_view name) {
  return std::any_of(std::begin(kCommands), std::end(kCommands), [name](const Command& c) { return c.named(name); });
}

// Every command's name, without registering them (for "did you mean").
std::vector<std::string> all_command_names() {
  std::vector<std::string> names{"help"};
  for (const Command& c : kCommands) names.emplace_back(c.name);
  for (const RepInfo& a : readable_reps()) {
    for (const RepInfo& b : readable_reps()) {
      if (a.rep != b.rep) names.push_back(std::string(a.name) + "2" + std::string(b.name));
    }
  }
  return names;
}

}  // namespace

// The names of `app`'s subcommands, hidden ones too, or of a command's options.
std::vector<std::string> command_names(CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(c->get_name());
  return names;
}
std::vector<std::string> option_names(const CLI::App& cmd) {
  std::vector<std::string> names;
  for (const CLI::Option* o : cmd.get_options()) {
    for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
  }
  return names;
}

// orient explain COMMAND ...: COMMAND runs with its own options and values, and shows the
// worked steps of its path before its output (cli/explain.hpp). Sets ctx.explain and
// drops "explain" from `args`; a usage error's status for a command explain does not take.
std::optional<int> explain_mode(std::vector<char*>& args, Context& ctx) {
  if (args.size() <= 2 || std::string_view(args[1]) != "explain" || args[2][0] == '-') return std::nullopt;
  const std::string target = args[2];
  const bool conversion = target.find('2') != std::string::npos;
  const bool command = is_command(target) || target == "help";
  const auto row = std::find_if(std::begin(kCommands), std::end(kCommands),
                                [&](const Command& c) { return c.name == target; });
  const bool known = row != std::end(kCommands) && row->explained;
  if (!known && !(conversion && command)) {
    std::string list;
    for (const Command& c : kCommands) {
      if (c.explained && c.name != "convert") list.append(", ").append(c.name);
    }
    const std::size_t last = list.rfind(", ");
    list.replace(last, 2, " and ");
    return usage_error(command ? "explain does not take " + target + ": it explains convert and every <a>2<b>" + list
                               : "explain: no command '" + target + "'" + did_you_mean(target, all_command_names()),
                       "explain");
  }
  ctx.explain = true;
  args.erase(args.begin() + 1);
  return std::nullopt;
}

// orient help [COMMAND]: the same text as --help.
void add_help(CLI::App& app, std::string& help_for, Context& ctx) {
  CLI::App* help = app.add_subcommand("help", "Show the help of orient, or of a command (as --help)");
  help->add_option("command", help_for, "The command")->type_name("COMMAND");
  help->callback([&app, &help_for, &ctx] {
    if (help_for.empty()) {  // (app.help() would show the selected command's: this one)
      write_text("", app.get_formatter()->make_help(&app, "orient", CLI::AppFormatMode::Normal));
      return;
    }
    CLI::App* cmd = nullptr;
    try {
      cmd = app.get_subcommand(help_for);
    } catch (const CLI::OptionNotFound&) {
      throw UsageError("no command '" + help_for + "'" + did_you_mean(help_for, command_names(app)));
    }
    write_text("", cmd->help("orient"));
    ctx.status = kSuccess;
  });
}

int run(int argc, char** argv) {
  // A closed pipe shows up as EPIPE from write, handled quietly (orient ... | head -1).
  std::signal(SIGPIPE, SIG_IGN);

  CLI::App app(description(), "orient");
  app.footer(footer);
  std::string version = std::string("orient ") + ORIENT_VERSION;
  if (std::string_view(ORIENT_COMMIT).size() != 0) version.append(" (commit ").append(ORIENT_COMMIT).append(")");
  app.set_version_flag("--version", version);
  app.require_subcommand(1);
  Context ctx;
  std::string help_for;  // orient help COMMAND

  // "--" ends the options, as everywhere: what follows is values (orient euler2quat -- 0 0
  // -5). Values orient reads as numbers need no "--", so it is dropped after the command.
  std::vector<char*> args(argv, argv + argc);
  for (std::size_t k = 2; k < args.size(); ++k) {
    if (std::string_view(args[k]) == "--") {
      args.erase(args.begin() + static_cast<std::ptrdiff_t>(k));
      break;
    }
  }
  argc = static_cast<int>(args.size());
  argv = args.data();

  if (const std::optional<int> refused = explain_mode(args, ctx)) return *refused;
  argc = static_cast<int>(args.size());
  argv = args.data();

  // Only the command being run is registered (a call per value costs its start-up); every
  // command for help, completions, a flag and an unknown name, which list them.
  if (args.size() > 1 && is_command(args[1]) && std::string_view(args[1]) != "completions") ctx.only = args[1];
  for (const Command& c : kCommands) {
    if (ctx.only.empty() || c.named(ctx.only)) c.setup(app, ctx);
  }
  if (ctx.only.empty()) add_help(app, help_for, ctx);

  auto command = [&app]() -> std::string {
    const auto subs = app.get_subcommands();
    return subs.empty() ? std::string() : subs.front()->get_name();
  };

  try {
    app.parse(argc, argv);
    return ctx.status;
  } catch (const CLI::CallForHelp&) {  // (written as every output is: a full disk is status 4)
    return written(app.help());
  } catch (const CLI::CallForAllHelp&) {
    return written(app.help("", CLI::AppFormatMode::All));
  } catch (const CLI::CallForVersion& e) {
    return written(std::string(e.what()) + "\n");
  } catch (const CLI::ParseError& e) {
    if (command().empty() && argc > 1 && argv[1][0] != '-') {
      return usage_error(std::string("unknown command '") + argv[1] + "'" + did_you_mean(argv[1], command_names(app)), "");
    }
    return usage_error(e.what(), command());
  } catch (const UsageError& e) {
    std::string what = e.what();
    // An unknown option: one of orient's that the command does not take, and why; or the
    // nearest of the command's.
    if (what.starts_with("unknown option ") && !command().empty()) {
      std::string flag = what.substr(15);
      flag = flag.substr(0, flag.find('='));
      const std::string why = not_taken(flag);
      what = !why.empty() ? command() + " does not take " + flag + ": " + why
                          : what + did_you_mean(flag, option_names(*app.get_subcommand(command())));
    }
    return usage_error(what, command());
  } catch (const io::NameError& e) {  // (found when the input's names are read)
    return usage_error(e.what(), command());
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "orient: %s: %s\n", e.where().text().c_str(), e.what());
    return kInvalidInput;
  } catch (const io::BrokenPipe&) {
    return kSuccess;  // the reader stopped reading (head -1): not a failure
  } catch (const io::IoError& e) {
    std::fprintf(stderr, "orient: %s\n", e.what());
    return kIoFailure;
  } catch (...) {
    std::string message;
    const int failure = unexpected_failure(std::current_exception(), message);
    std::fprintf(stderr, "orient: %s\n", message.c_str());
    return failure;
  }
}

}  // namespace orient::cli
