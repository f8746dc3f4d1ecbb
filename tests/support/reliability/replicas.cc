#include "tests/support/reliability/replicas.h"

#include "absl/time/clock.h"
#include "absl/time/time.h"

namespace sprung::testing {

std::vector<std::string> ReplicaArgs(const std::string& id) {
  return {"--replica-id", id, "--lease-ttl", "2"};
}

absl::StatusOr<std::unique_ptr<CoordinatorProcess>> StartReplica(StudyCluster& cluster,
                                                                const std::string& id) {
  CoordinatorProcessOptions options;
  options.db = cluster.db();
  for (int i = 0; i < cluster.num_workers(); ++i) {
    options.workers.push_back(cluster.worker_address(i));
  }
  options.extra_args = ReplicaArgs(id);
  return CoordinatorProcess::Start(options);
}

std::optional<storage::Lease> LeaseOf(storage::StudyStore& store, const std::string& study_id) {
  absl::StatusOr<std::vector<storage::Lease>> all = store.ListLeases();
  if (!all.ok()) return std::nullopt;
  for (const storage::Lease& l : *all) {
    if (l.study_id == study_id) return l;
  }
  return std::nullopt;
}

std::map<std::string, std::set<std::string>> LiveLeases(storage::StudyStore& store) {
  std::map<std::string, std::set<std::string>> out;
  absl::StatusOr<std::vector<storage::Lease>> all = store.ListLeases();
  if (!all.ok()) return out;
  const int64_t now = absl::ToUnixMillis(absl::Now());
  for (const storage::Lease& l : *all) {
    if (l.expires_at_ms > now) out[l.holder].insert(l.study_id);
  }
  return out;
}

}  // namespace sprung::testing
