// How a verb plugs into the `sprung` binary.
//
// A verb is one file exposing `Verb AddFooVerb(CLI::App& app)`: it adds its subcommand and
// options to `app`, keeps the option values in state it owns (captured by `run`), and returns
// the subcommand with the function main calls when that subcommand was chosen. Adding a verb
// is writing that file, declaring it in cli/verbs.h and listing it in main.cc.
//
//   Verb AddFooVerb(CLI::App& app) {
//     auto flags = std::make_shared<FooFlags>();
//     CLI::App* cmd = app.add_subcommand("foo", "does foo");
//     cmd->add_option("--bar", flags->bar, "the bar");
//     return {cmd, [flags] { return RunFoo(*flags); }};
//   }
//
// `run` returns the process exit code (see ExitCode) and writes results to stdout, errors to
// stderr.
#ifndef SPRUNG_CLI_VERB_H_
#define SPRUNG_CLI_VERB_H_

#include <functional>
#include <iosfwd>
#include <string>

#include "CLI/CLI.hpp"
#include "absl/status/status.h"

namespace sprung::cli {

// Exit codes shared by every verb (docs/cli.md, "Conventions").
enum ExitCode : int {
  kExitOk = 0,
  kExitFailure = 1,  // the work ran and failed (a refused request, a failed evaluation, I/O)
  kExitUsage = 2,    // the command line or an input file is wrong
};

struct Verb {
  CLI::App* command = nullptr;
  std::function<int()> run;
};

// Prints "sprung <verb>: <message>" to stderr and returns `code`; verbs end with
// `return Fail(...)` so every error looks the same.
int Fail(std::string_view verb, const absl::Status& status, int code);

// The environment variable's value, or `fallback` when it is unset or empty.
std::string EnvOr(const char* name, std::string fallback);

}  // namespace sprung::cli

#endif  // SPRUNG_CLI_VERB_H_
