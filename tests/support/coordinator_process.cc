#include "tests/support/coordinator_process.h"

#include <algorithm>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/status_macros.h"
#include "tests/support/binaries.h"

namespace sprung::testing {

absl::StatusOr<std::unique_ptr<CoordinatorProcess>> CoordinatorProcess::Start(
    const CoordinatorProcessOptions& options) {
  SPRUNG_ASSIGN_OR_RETURN(std::string binary, BuiltBinary("coordinator/sprung-coordinator"));
  ChildProcessOptions child;
  child.binary = binary;
  child.args = {"--listen", "127.0.0.1:0", "--db", options.db, "--workers",
                absl::StrJoin(options.workers, ",")};
  child.args.insert(child.args.end(), options.extra_args.begin(), options.extra_args.end());
  // A killed coordinator's successor has another replica id (HOST:PID) and waits for the
  // leases of the studies it resumes to expire: 3 s in tests rather than the default 15.
  if (std::find(options.extra_args.begin(), options.extra_args.end(), "--lease-ttl") ==
      options.extra_args.end()) {
    child.args.insert(child.args.end(), {"--lease-ttl", "3"});
  }
  SPRUNG_ASSIGN_OR_RETURN(auto process, ChildProcess::Start(child));
  SPRUNG_ASSIGN_OR_RETURN(
      auto line, process->WaitForLine(R"(^sprung-coordinator listening on (\S+):([0-9]+)$)",
                                      options.startup_timeout));
  int port = 0;
  if (!absl::SimpleAtoi(line[2], &port) || port <= 0) {
    return absl::InternalError(absl::StrCat("bad port in '", line[0], "'"));
  }
  return std::unique_ptr<CoordinatorProcess>(
      new CoordinatorProcess(std::move(process), absl::StrCat("127.0.0.1:", port)));
}

}  // namespace sprung::testing
