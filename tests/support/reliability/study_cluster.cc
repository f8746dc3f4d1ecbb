#include "tests/support/reliability/study_cluster.h"

#include <signal.h>

#include <utility>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"

namespace sprung::testing {
namespace {

// SIGKILL and reap, so the port is free and the process gone when this returns.
absl::Status KillAndReap(ChildProcess& process) {
  SPRUNG_RETURN_IF_ERROR(process.Signal(SIGKILL));
  return process.Wait(absl::Seconds(10)).status();
}

}  // namespace

absl::StatusOr<std::unique_ptr<StudyCluster>> StudyCluster::Start(
    const StudyClusterOptions& options) {
  std::unique_ptr<StudyCluster> c(new StudyCluster);
  c->options_ = options;
  SPRUNG_ASSIGN_OR_RETURN(auto pg, pgtest::LocalPostgres::Start());
  c->postgres_ = std::move(pg);
  c->db_ = c->postgres_->ConnectionString();
  for (int i = 0; i < options.workers; ++i) {
    auto w = WorkerProcess::Start({});
    if (!w.ok()) return absl::Status(w.status().code(), absl::StrCat("worker ", i, ": ",
                                                                     w.status().message()));
    c->addresses_.push_back((*w)->address());
    c->workers_.push_back(std::move(*w));
  }
  SPRUNG_RETURN_IF_ERROR(c->StartCoordinator());
  return c;
}

absl::Status StudyCluster::KillWorker(int i) {
  if (workers_[i] == nullptr) return absl::FailedPreconditionError("worker is not running");
  absl::Status s = KillAndReap(workers_[i]->process());
  workers_[i].reset();
  return s;
}

absl::Status StudyCluster::StartWorker(int i) {
  if (workers_[i] != nullptr) return absl::FailedPreconditionError("worker is running");
  WorkerProcessOptions options;
  options.port = std::stoi(addresses_[i].substr(addresses_[i].rfind(':') + 1));
  SPRUNG_ASSIGN_OR_RETURN(auto w, WorkerProcess::Start(options));
  workers_[i] = std::move(w);
  return absl::OkStatus();
}

absl::Status StudyCluster::KillCoordinator() {
  if (coordinator_ == nullptr) return absl::FailedPreconditionError("coordinator not running");
  client_.reset();
  absl::Status s = KillAndReap(coordinator_->process());
  coordinator_.reset();
  return s;
}

absl::Status StudyCluster::StartCoordinator() {
  if (coordinator_ != nullptr) return absl::FailedPreconditionError("coordinator is running");
  CoordinatorProcessOptions options;
  options.db = db_;
  options.workers = addresses_;
  options.extra_args = options_.coordinator_args;
  SPRUNG_ASSIGN_OR_RETURN(auto c, CoordinatorProcess::Start(options));
  coordinator_ = std::move(c);
  client_ = std::make_unique<cli::StudiesClient>(coordinator_->address());
  return absl::OkStatus();
}

}  // namespace sprung::testing
