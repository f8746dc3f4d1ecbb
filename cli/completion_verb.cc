// sprung completion bash: prints a bash completion script made from the same CLI11
// definitions as --help (cli/completion.h). Install: source <(sprung completion bash), or
// write it to /etc/bash_completion.d/sprung.
#include <iostream>
#include <memory>
#include <string>

#include "absl/strings/str_cat.h"
#include "cli/completion.h"
#include "cli/verbs.h"

namespace sprung::cli {

Verb AddCompletionVerb(CLI::App& app) {
  auto shell = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "completion", "print a shell completion script (bash): source <(sprung completion bash)");
  command->add_option("shell", *shell, "the shell: bash")->required();
  CLI::App* root = &app;
  return {command, [shell, root] {
            if (*shell != "bash") {
              return Fail("completion",
                          absl::InvalidArgumentError(absl::StrCat(
                              "shell: '", *shell, "' is not supported (known: bash)")),
                          kExitUsage);
            }
            std::cout << BashCompletion(*root, "sprung");
            return static_cast<int>(kExitOk);
          }};
}

}  // namespace sprung::cli
