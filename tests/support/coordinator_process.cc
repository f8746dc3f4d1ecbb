#include "tests/support/coordinator_process.h"

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "tests/support/binaries.h"

namespace sprung::testing {

absl::StatusOr<std::unique_ptr<CoordinatorProcess>> CoordinatorProcess::Start(
    const CoordinatorProcessOptions& options) {
  absl::StatusOr<std::string> binary = BuiltBinary("coordinator/sprung-coordinator");
  if (!binary.ok()) return binary.status();
  ChildProcessOptions child;
  child.binary = *binary;
  child.args = {"--listen", "127.0.0.1:0", "--db", options.db, "--workers",
                absl::StrJoin(options.workers, ",")};
  child.args.insert(child.args.end(), options.extra_args.begin(), options.extra_args.end());
  auto process = ChildProcess::Start(child);
  if (!process.ok()) return process.status();
  auto line = (*process)->WaitForLine(R"(^sprung-coordinator listening on (\S+):([0-9]+)$)",
                                      options.startup_timeout);
  if (!line.ok()) return line.status();
  int port = 0;
  if (!absl::SimpleAtoi((*line)[2], &port) || port <= 0) {
    return absl::InternalError(absl::StrCat("bad port in '", (*line)[0], "'"));
  }
  return std::unique_ptr<CoordinatorProcess>(
      new CoordinatorProcess(*std::move(process), absl::StrCat("127.0.0.1:", port)));
}

}  // namespace sprung::testing
