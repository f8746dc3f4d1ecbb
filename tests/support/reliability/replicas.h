// Coordinator replicas on one cluster's database and workers, for the multi-replica tests
// (docs/operations.md, "Several coordinators"): starting another replica, and reading who
// holds which study straight from PostgreSQL.
#ifndef SPRUNG_TESTS_SUPPORT_RELIABILITY_REPLICAS_H_
#define SPRUNG_TESTS_SUPPORT_RELIABILITY_REPLICAS_H_

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "storage/study_store.h"
#include "tests/support/coordinator_process.h"
#include "tests/support/reliability/study_cluster.h"

namespace sprung::testing {

// The command-line arguments of replica `id`: "--replica-id ID --lease-ttl 2".
std::vector<std::string> ReplicaArgs(const std::string& id);

// Another coordinator (replica `id`) on the cluster's database and workers.
absl::StatusOr<std::unique_ptr<CoordinatorProcess>> StartReplica(StudyCluster& cluster,
                                                                const std::string& id);

// The study's lease as stored (expired or not), or nullopt.
std::optional<storage::Lease> LeaseOf(storage::StudyStore& store, const std::string& study_id);

// The studies each holder's unexpired leases cover, by this machine's clock.
std::map<std::string, std::set<std::string>> LiveLeases(storage::StudyStore& store);

}  // namespace sprung::testing

#endif  // SPRUNG_TESTS_SUPPORT_RELIABILITY_REPLICAS_H_
