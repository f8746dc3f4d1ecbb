#include "tests/support/sprung_cli.h"

#include "common/status_macros.h"
#include "tests/support/binaries.h"

namespace sprung::testing {

absl::StatusOr<CommandResult> RunSprung(const std::vector<std::string>& args,
                                        absl::Duration timeout) {
  SPRUNG_ASSIGN_OR_RETURN(std::string cli, CliBinary());
  ChildProcessOptions options;
  options.binary = cli;
  options.args = args;
  options.unset_env = {"SPRUNG_WORKER", "SPRUNG_COORDINATOR"};
  return RunCommand(options, timeout);
}

}  // namespace sprung::testing
