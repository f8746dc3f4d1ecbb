// A real sprung-worker process on a loopback port, for tests and benchmarks.
//
//   absl::StatusOr<std::unique_ptr<WorkerProcess>> worker = WorkerProcess::Start({});
//   ASSERT_TRUE(worker.ok()) << worker.status();
//   auto channel = grpc::CreateChannel((*worker)->address(), ...);
//
// The worker listens on 127.0.0.1:0 (or options.port) and Start returns once it has printed its
// "sprung-worker listening on HOST:PORT" line, so there is no port race and no polling.
// Destroying a WorkerProcess SIGKILLs a worker still running. Not thread-safe.
#ifndef SPRUNG_TESTS_SUPPORT_WORKER_PROCESS_H_
#define SPRUNG_TESTS_SUPPORT_WORKER_PROCESS_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "tests/support/child_process.h"

namespace sprung::testing {

struct WorkerProcessOptions {
  int threads = 1;                      // --threads; 1 keeps tests light on shared machines
  // --listen 127.0.0.1:PORT. 0 (the default) lets the worker pick a free port, which has no
  // race; a fixed port is for bringing a worker back where a coordinator expects it.
  int port = 0;
  std::vector<std::string> extra_args;  // appended to the command line
  std::string binary;                   // default: WorkerBinary()
  absl::Duration startup_timeout = absl::Seconds(30);
};

class WorkerProcess {
 public:
  // FAILED_PRECONDITION / NOT_FOUND when the binary is missing, DEADLINE_EXCEEDED or
  // FAILED_PRECONDITION (with the worker's stderr) when it does not come up.
  static absl::StatusOr<std::unique_ptr<WorkerProcess>> Start(const WorkerProcessOptions& options);

  const std::string& address() const { return address_; }  // "127.0.0.1:PORT"
  int port() const { return port_; }
  ChildProcess& process() { return *process_; }

  // SIGTERM, then SIGKILL after `grace`; how the worker ended.
  absl::StatusOr<ExitStatus> Stop(absl::Duration grace = absl::Seconds(15)) {
    return process_->Stop(grace);
  }

 private:
  WorkerProcess(std::unique_ptr<ChildProcess> process, std::string address, int port)
      : process_(std::move(process)), address_(std::move(address)), port_(port) {}

  std::unique_ptr<ChildProcess> process_;
  std::string address_;
  int port_;
};

}  // namespace sprung::testing

#endif  // SPRUNG_TESTS_SUPPORT_WORKER_PROCESS_H_
