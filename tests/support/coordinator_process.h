// A real sprung-coordinator process on a loopback port, for multi-process tests.
//
//   auto coordinator = CoordinatorProcess::Start({.db = pg->ConnectionString(),
//                                                 .workers = {w1->address(), w2->address()}});
//   auto stub = sprung::v1::Studies::NewStub(grpc::CreateChannel((*coordinator)->address(), ...));
//
// Start returns once the coordinator has printed "sprung-coordinator listening on HOST:PORT"
// (it listens on port 0, so there is no port race). Destroying it SIGKILLs a coordinator
// still running. Not thread-safe.
#ifndef SPRUNG_TESTS_SUPPORT_COORDINATOR_PROCESS_H_
#define SPRUNG_TESTS_SUPPORT_COORDINATOR_PROCESS_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "tests/support/child_process.h"

namespace sprung::testing {

struct CoordinatorProcessOptions {
  std::string db;                       // --db
  std::vector<std::string> workers;     // joined into --workers
  std::vector<std::string> extra_args;  // appended to the command line
  // (with "--lease-ttl 3" unless extra_args sets it: a restarted coordinator is a new replica)
  absl::Duration startup_timeout = absl::Seconds(60);
};

class CoordinatorProcess {
 public:
  static absl::StatusOr<std::unique_ptr<CoordinatorProcess>> Start(
      const CoordinatorProcessOptions& options);

  const std::string& address() const { return address_; }  // "127.0.0.1:PORT"
  ChildProcess& process() { return *process_; }

 private:
  CoordinatorProcess(std::unique_ptr<ChildProcess> process, std::string address)
      : process_(std::move(process)), address_(std::move(address)) {}
  std::unique_ptr<ChildProcess> process_;
  std::string address_;
};

}  // namespace sprung::testing

#endif  // SPRUNG_TESTS_SUPPORT_COORDINATOR_PROCESS_H_
