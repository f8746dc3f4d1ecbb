#include "tests/support/worker_process.h"

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "tests/support/binaries.h"

namespace sprung::testing {

absl::StatusOr<std::unique_ptr<WorkerProcess>> WorkerProcess::Start(
    const WorkerProcessOptions& options) {
  std::string binary = options.binary;
  if (binary.empty()) {
    SPRUNG_ASSIGN_OR_RETURN(std::string built, WorkerBinary());
    binary = built;
  }
  ChildProcessOptions child;
  child.binary = binary;
  child.args = {"--listen", absl::StrCat("127.0.0.1:", options.port), "--threads", absl::StrCat(options.threads)};
  child.args.insert(child.args.end(), options.extra_args.begin(), options.extra_args.end());
  SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<ChildProcess> process, ChildProcess::Start(child));
  SPRUNG_ASSIGN_OR_RETURN(std::vector<std::string> line,
                          process->WaitForLine(R"(^sprung-worker listening on (\S+):([0-9]+)$)",
                                               options.startup_timeout));
  int port = 0;
  if (!absl::SimpleAtoi(line[2], &port) || port <= 0) {
    return absl::InternalError(absl::StrCat("bad port in '", line[0], "'"));
  }
  return std::unique_ptr<WorkerProcess>(
      new WorkerProcess(std::move(process), absl::StrCat("127.0.0.1:", port), port));
}

}  // namespace sprung::testing
