// completions bash|zsh|fish: shell completion scripts, generated from the parser's own
// definitions (every command and option as CLI11 holds them; the values an option takes from
// its type name's kind, cli/options.hpp), so that they cannot drift from the program.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/errors.hpp"
#include "cli/files.hpp"
#include "cli/options.hpp"

namespace orient::cli {

namespace {

struct Command {
  std::string name;
  std::vector<std::string> options;  // --long names
};

std::vector<Command> commands_of(CLI::App& app) {
  std::vector<Command> out;
  for (CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (c->get_name() == "completions") continue;
    Command cmd{c->get_name(), {"--help"}};
    for (const CLI::Option* o : c->get_options()) {
      for (const std::string& l : o->get_lnames()) {
        if (l != "help") cmd.options.push_back("--" + l);
      }
    }
    out.push_back(std::move(cmd));
  }
  return out;
}

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s.append(s.empty() ? "" : " ").append(w);
  return s;
}

// The values an option takes, when they are a list: its type name's kind (options.hpp),
// the names of the table that defines them. Flags that take one kind share a line.
struct Values {
  std::vector<std::string> flags;
  std::vector<std::string> words;  // empty: files
};

std::vector<Values> value_lists(CLI::App& app) {
  std::vector<Values> out;
  std::vector<const ValueKind*> kinds;
  std::vector<std::string> seen;
  for (CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; })) {
    for (const CLI::Option* o : c->get_options()) {
      const ValueKind* kind = value_kind(o->get_type_name());
      if (kind == nullptr) continue;
      for (const std::string& l : o->get_lnames()) {
        const std::string flag = "--" + l;
        if (std::find(seen.begin(), seen.end(), flag) != seen.end()) continue;
        seen.push_back(flag);
        const auto k = std::find(kinds.begin(), kinds.end(), kind);
        if (k == kinds.end()) {
          kinds.push_back(kind);
          out.push_back({{flag}, kind->values != nullptr ? kind->values() : std::vector<std::string>{}});
        } else {
          out[static_cast<std::size_t>(k - kinds.begin())].flags.push_back(flag);
        }
      }
    }
  }
  return out;
}

std::string bash(CLI::App& app) {
  const std::vector<Command> cmds = commands_of(app);
  std::vector<std::string> names;
  for (const Command& c : cmds) names.push_back(c.name);
  std::string s = "# bash completion for orient, made by 'orient completions bash'\n"
                  "_orient() {\n"
                  "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"${COMP_WORDS[COMP_CWORD-1]}\"\n"
                  "  if [ \"$COMP_CWORD\" -eq 1 ]; then\n"
                  "    COMPREPLY=($(compgen -W \"" + join(names) + " --help --version\" -- \"$cur\"))\n"
                  "    return\n"
                  "  fi\n"
                  "  case \"$prev\" in\n";
  for (const Values& v : value_lists(app)) {
    std::string flags;
    for (const std::string& f : v.flags) flags.append(flags.empty() ? "" : "|").append(f);
    s += "    " + flags + ") COMPREPLY=($(compgen " + (v.words.empty() ? "-f" : "-W \"" + join(v.words) + "\"") +
         " -- \"$cur\")); return ;;\n";
  }
  s += "  esac\n  local opts=\"\"\n  case \"${COMP_WORDS[1]}\" in\n";
  for (const Command& c : cmds) s += "    " + c.name + ") opts=\"" + join(c.options) + "\" ;;\n";
  s += "  esac\n"
       "  COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n"
       "}\n"
       "complete -F _orient orient\n";
  return s;
}

std::string zsh(CLI::App& app) {
  return "#compdef orient\n# zsh completion for orient, made by 'orient completions zsh': the bash one, through\n"
         "# zsh's bashcompinit.\nautoload -U +X bashcompinit && bashcompinit\n" +
         bash(app);
}

std::string fish(CLI::App& app) {
  const std::vector<Command> cmds = commands_of(app);
  std::vector<std::string> names;
  for (const Command& c : cmds) names.push_back(c.name);
  std::string s = "# fish completion for orient, made by 'orient completions fish'\n"
                  "complete -c orient -f -n '__fish_use_subcommand' -a '" + join(names) + "'\n";
  const std::vector<Values> lists = value_lists(app);
  for (const Command& c : cmds) {
    for (const std::string& o : c.options) {
      std::string values;
      for (const Values& v : lists) {
        for (const std::string& f : v.flags) {
          if (f == o) values = v.words.empty() ? " -r -F" : " -x -a '" + join(v.words) + "'";
        }
      }
      s += "complete -c orient -n '__fish_seen_subcommand_from " + c.name + "' -l " + o.substr(2) + values + "\n";
    }
  }
  return s;
}

// The man page: the template (man/orient.1.in) read from standard input, each line
// `.\" orient: options SECTION` replaced by the table's entries of that section.
std::string man_page() {
  std::string page, line;
  const std::string marker = ".\\\" orient: options ";
  for (int c; (c = std::getchar()) != EOF;) {
    line += static_cast<char>(c);
    if (c != '\n') continue;
    if (line.starts_with(marker)) {
      const std::string section = line.substr(marker.size(), line.size() - marker.size() - 1);
      const std::string entries = man_entries(section);
      if (entries.empty()) throw UsageError("completions man: no options are documented in section '" + section + "'");
      page += entries;
    } else {
      page += line;
    }
    line.clear();
  }
  return page + line;
}

}  // namespace

void setup_completions(CLI::App& app, Context& ctx) {
  auto shell = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("completions", "Print a shell completion script: bash, zsh or fish");
  cmd->add_option("shell", *shell, "bash, zsh or fish")->type_name("SHELL")->required();
  cmd->group("");  // (installed with orient; not a command people type)
  cmd->callback([&app, shell, &ctx] {
    std::string script;
    if (*shell == "bash") {
      script = bash(app);
    } else if (*shell == "zsh") {
      script = zsh(app);
    } else if (*shell == "fish") {
      script = fish(app);
    } else if (*shell == "man") {  // (the build's: man/orient.1.in on standard input)
      script = man_page();
    } else {
      throw UsageError("completions " + *shell + ": give bash, zsh or fish" + did_you_mean(*shell, {"bash", "zsh", "fish"}));
    }
    write_text("", script);  // (a full disk: IoError, status 4)
    ctx.status = kSuccess;
  });
}

}  // namespace orient::cli
