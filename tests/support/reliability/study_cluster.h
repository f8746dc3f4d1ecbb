// StudyCluster: everything a fault test needs, as real processes it can hurt: its own
// PostgreSQL server (LocalPostgres), N sprung-worker processes and one sprung-coordinator,
// all on loopback.
//
//   auto cluster = StudyCluster::Start({.workers = 2, .coordinator_args = {"--call-timeout", "2"}});
//   ASSERT_TRUE(cluster.ok()) << cluster.status();
//   auto study = (*cluster)->client().Create(spec);
//   ASSERT_TRUE((*cluster)->KillWorker(0).ok());          // SIGKILL, reaped
//   ASSERT_TRUE((*cluster)->StartWorker(0).ok());         // back on the same port
//
// Each worker keeps the port it first got, so the coordinator (which was given the addresses
// once, at its start) finds a restarted worker where it expects it. Members are destroyed
// coordinator first, PostgreSQL last, so nothing outlives what it talks to.
//
// Not thread-safe; drive it from the test's main thread (children and the PostgreSQL server
// get SIGKILL if the thread that started them exits).
#ifndef SPRUNG_TESTS_SUPPORT_RELIABILITY_STUDY_CLUSTER_H_
#define SPRUNG_TESTS_SUPPORT_RELIABILITY_STUDY_CLUSTER_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "cli/client/studies_client.h"
#include "storage/postgres/testing/local_postgres.h"
#include "tests/support/coordinator_process.h"
#include "tests/support/worker_process.h"

namespace sprung::testing {

struct StudyClusterOptions {
  int workers = 2;
  // Appended to the coordinator's command line (e.g. "--call-timeout", "2").
  std::vector<std::string> coordinator_args;
};

class StudyCluster {
 public:
  // Starts PostgreSQL, the workers and the coordinator; the first failure is returned with
  // the reason (initdb's log, a child's stderr, ...).
  static absl::StatusOr<std::unique_ptr<StudyCluster>> Start(const StudyClusterOptions& options);

  pgtest::LocalPostgres& postgres() { return *postgres_; }
  // libpq connection string of the study database (for PostgresStudyStore in the test).
  const std::string& db() const { return db_; }

  int num_workers() const { return static_cast<int>(workers_.size()); }
  // The worker's fixed address "127.0.0.1:PORT", whether it is running or not.
  const std::string& worker_address(int i) const { return addresses_[i]; }
  // nullptr while worker i is killed.
  WorkerProcess* worker(int i) { return workers_[i].get(); }
  // SIGKILL worker i and reap it.
  absl::Status KillWorker(int i);
  // Starts worker i again on its original port.
  absl::Status StartWorker(int i);

  // nullptr while the coordinator is killed.
  CoordinatorProcess* coordinator() { return coordinator_.get(); }
  // SIGKILL the coordinator and reap it.
  absl::Status KillCoordinator();
  // Starts a coordinator (again) on the same database and workers; it resumes unfinished
  // studies. A new port each time: use client() afterwards, not an older client.
  absl::Status StartCoordinator();
  // A client of the current coordinator. REQUIRES: coordinator() != nullptr.
  cli::StudiesClient& client() { return *client_; }

 private:
  StudyCluster() = default;

  StudyClusterOptions options_;
  // Declaration order is destruction order reversed: coordinator, workers, then PostgreSQL.
  std::unique_ptr<pgtest::LocalPostgres> postgres_;
  std::string db_;
  std::vector<std::string> addresses_;
  std::vector<std::unique_ptr<WorkerProcess>> workers_;
  std::unique_ptr<CoordinatorProcess> coordinator_;
  std::unique_ptr<cli::StudiesClient> client_;
};

}  // namespace sprung::testing

#endif  // SPRUNG_TESTS_SUPPORT_RELIABILITY_STUDY_CLUSTER_H_
