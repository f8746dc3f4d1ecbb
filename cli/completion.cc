#include "cli/completion.h"

#include <algorithm>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace sprung::cli {
namespace {

// What can follow at one place of the command tree: "" for the program itself, "/doe/design"
// for a nested verb.
struct Level {
  std::string path;
  std::vector<std::string> verbs;   // subcommands
  std::vector<std::string> flags;   // every spelling: --json, -h, --help
  std::vector<std::string> valued;  // the flags among them that take a value
};

void Collect(const CLI::App& app, const std::string& path, std::vector<Level>* levels) {
  Level level;
  level.path = path;
  for (const CLI::Option* option : app.get_options()) {
    if (option->get_positional() && option->get_lnames().empty() &&
        option->get_snames().empty()) {
      continue;  // a positional: completed as a file name
    }
    std::vector<std::string> names;
    for (const std::string& n : option->get_lnames()) names.push_back("--" + n);
    for (const std::string& n : option->get_snames()) names.push_back("-" + n);
    level.flags.insert(level.flags.end(), names.begin(), names.end());
    if (option->get_items_expected_min() > 0) {  // a flag expects none
      level.valued.insert(level.valued.end(), names.begin(), names.end());
    }
  }
  const std::vector<const CLI::App*> subcommands =
      app.get_subcommands([](const CLI::App*) { return true; });
  for (const CLI::App* sub : subcommands) level.verbs.push_back(sub->get_name());
  levels->push_back(level);
  for (const CLI::App* sub : subcommands) {
    Collect(*sub, absl::StrCat(path, "/", sub->get_name()), levels);
  }
}

}  // namespace

std::string BashCompletion(const CLI::App& app, const std::string& program) {
  std::vector<Level> levels;
  Collect(app, "", &levels);
  std::string function = "_" + program;
  std::replace(function.begin(), function.end(), '-', '_');

  std::vector<std::string> paths;  // every verb's path, for the walk over the words typed
  for (const Level& l : levels) {
    if (!l.path.empty()) paths.push_back(l.path);
  }
  std::string script = absl::StrCat(
      "# bash completion for ", program, ", generated from its --help definitions:\n",
      "#   source <(", program, " completion bash)\n", function, "() {\n",
      "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" prev=\"${COMP_WORDS[COMP_CWORD-1]}\"\n",
      "  local path=\"\" i\n",
      "  for ((i = 1; i < COMP_CWORD; i++)); do\n",
      "    case \"$path/${COMP_WORDS[i]}\" in\n",
      "      ", absl::StrJoin(paths, "|"), ") path=\"$path/${COMP_WORDS[i]}\" ;;\n",
      "    esac\n",
      "  done\n",
      "  local verbs=\"\" flags=\"\" valued=\"\"\n",
      "  case \"$path\" in\n");
  for (const Level& l : levels) {
    absl::StrAppend(&script, "    \"", l.path, "\") verbs=\"", absl::StrJoin(l.verbs, " "),
                    "\" flags=\"", absl::StrJoin(l.flags, " "), "\" valued=\"",
                    absl::StrJoin(l.valued, " "), "\" ;;\n");
  }
  absl::StrAppend(
      &script, "  esac\n",
      // File names one per line (they may hold spaces), marked as file names only there, so
      // that a verb is never completed as a directory of the same name.
      "  if [[ -n \"$valued\" && \" $valued \" == *\" $prev \"* ]] ||\n",
      "     [[ \"$cur\" != -* && -z \"$verbs\" ]]; then\n",
      "    local IFS=$'\\n'\n",
      "    compopt -o filenames 2>/dev/null\n",
      "    COMPREPLY=($(compgen -f -- \"$cur\"))\n",
      "  elif [[ \"$cur\" == -* ]]; then\n",
      "    COMPREPLY=($(compgen -W \"$flags\" -- \"$cur\"))\n",
      "  else\n",
      "    COMPREPLY=($(compgen -W \"$verbs\" -- \"$cur\"))\n",
      "  fi\n",
      "}\n",
      "complete -F ", function, " ", program, "\n");
  return script;
}

}  // namespace sprung::cli
