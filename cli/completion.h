// Shell completion generated from the CLI11 definitions that --help prints, so the two cannot
// disagree: verbs (and nested verbs such as `doe design`), each verb's flags, and file names
// after a flag that takes a value and for positionals.
//
//   std::cout << BashCompletion(app, "sprung");   // sprung completion bash
//   # then, in bash: source <(sprung completion bash)
//
// Pure function of `app`; thread-safe for a const app.
#ifndef SPRUNG_CLI_COMPLETION_H_
#define SPRUNG_CLI_COMPLETION_H_

#include <string>

#include "CLI/CLI.hpp"

namespace sprung::cli {

// A bash script defining `_<program>` (dashes become underscores) and registering it with
// `complete -F` for `program`.
std::string BashCompletion(const CLI::App& app, const std::string& program);

}  // namespace sprung::cli

#endif  // SPRUNG_CLI_COMPLETION_H_
