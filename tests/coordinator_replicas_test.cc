// Two coordinator replicas on one PostgreSQL (issue 19; docs/operations.md, "Several
// coordinators"), as real processes with two real workers: a study runs on the replica that
// took its lease, the other leaves it alone, and when the holder is SIGKILLed the other
// resumes it within about the lease time; it completes with every evaluation stored once and
// the front of an uninterrupted run.
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"
#include "storage/postgres/postgres_study_store.h"
#include "tests/support/coordinator_process.h"
#include "tests/support/reliability/study_checks.h"
#include "tests/support/reliability/study_cluster.h"

namespace sprung {
namespace {

using testing::StudyCluster;

constexpr absl::Duration kStudyTimeout = absl::Minutes(2);

std::optional<storage::Lease> LeaseOf(storage::StudyStore& store, const std::string& id) {
  absl::StatusOr<std::vector<storage::Lease>> all = store.ListLeases();
  if (!all.ok()) return std::nullopt;
  for (const storage::Lease& l : *all) {
    if (l.study_id == id) return l;
  }
  return std::nullopt;
}

std::vector<std::string> Replica(const std::string& id) {
  return {"--replica-id", id, "--lease-ttl", "2"};
}

// Another coordinator on the cluster's database and workers.
absl::StatusOr<std::unique_ptr<testing::CoordinatorProcess>> SecondReplica(StudyCluster& c,
                                                                        const std::string& id) {
  testing::CoordinatorProcessOptions options;
  options.db = c.db();
  options.workers = {c.worker_address(0), c.worker_address(1)};
  options.extra_args = Replica(id);
  return testing::CoordinatorProcess::Start(options);
}

TEST(CoordinatorReplicas, AKilledHoldersStudyIsResumedByTheOtherReplicaWithEveryEvaluationOnce) {
  auto cluster = StudyCluster::Start({.workers = 2, .coordinator_args = Replica("replica-a")});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  auto b = SecondReplica(c, "replica-b");
  ASSERT_TRUE(b.ok()) << b.status();
  cli::StudiesClient b_client((*b)->address());

  auto spec = testing::QuarterCarStudy(8);
  ASSERT_TRUE(spec.ok()) << spec.status();
  const absl::StatusOr<testing::Front> reference =
      testing::UninterruptedFront(b_client, *spec, kStudyTimeout);
  ASSERT_TRUE(reference.ok()) << reference.status();

  auto study = c.client().Create(*spec);
  ASSERT_TRUE(study.ok()) << study.status();
  auto store = storage::PostgresStudyStore::Connect(c.db(), {});
  ASSERT_TRUE(store.ok()) << store.status();
  ASSERT_TRUE(testing::WaitForGeneration(c.client(), study->id(), 1, kStudyTimeout).ok());
  auto mid = b_client.Get(study->id());  // any replica answers for any study
  ASSERT_TRUE(mid.ok()) << mid.status();
  ASSERT_LT(mid->generation(), 7);  // mid-way: the other replica has work to resume
  // a holds it and b, which looks every 2/3 s, has left it alone.
  std::optional<storage::Lease> held = LeaseOf(**store, study->id());
  ASSERT_TRUE(held.has_value());
  EXPECT_EQ(held->holder, "replica-a");
  EXPECT_EQ(held->epoch, 1);

  ASSERT_TRUE(c.KillCoordinator().ok());
  const absl::Time killed = absl::Now();
  while (absl::Now() - killed < absl::Seconds(15)) {
    held = LeaseOf(**store, study->id());
    if (held.has_value() && held->holder == "replica-b") break;
    absl::SleepFor(absl::Milliseconds(50));
  }
  ASSERT_TRUE(held.has_value() && held->holder == "replica-b") << "not taken over in 15 s";
  EXPECT_EQ(held->epoch, 2);
  std::cout << "taken over " << absl::ToDoubleSeconds(absl::Now() - killed)
            << " s after the kill (lease 2 s)\n";
  auto done = testing::WaitUntilFinished(b_client, study->id(), kStudyTimeout);
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->state(), v1::COMPLETED) << done->message();
  EXPECT_EQ(done->evaluations_done(), 800);
  auto stored = testing::ReadStoredEvaluations(c.db(), study->id());
  ASSERT_TRUE(stored.ok()) << stored.status();
  EXPECT_EQ(stored->rows, 800);
  EXPECT_EQ(static_cast<int64_t>(stored->ids.size()), stored->rows) << "duplicated evaluations";
  auto front = testing::FinalFront(b_client, study->id());
  ASSERT_TRUE(front.ok()) << front.status();
  EXPECT_EQ(*front, *reference);
}

// WatchStudy on the replica that does not run the study follows it through the stored record
// to the end, instead of answering one event: behind a load balancer the watch may reach any
// replica.
TEST(CoordinatorReplicas, WatchingOnTheOtherReplicaFollowsTheStudyToItsEnd) {
  auto cluster = StudyCluster::Start({.workers = 2, .coordinator_args = Replica("replica-a")});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  auto b = SecondReplica(c, "replica-b");
  ASSERT_TRUE(b.ok()) << b.status();
  cli::StudiesClient b_client((*b)->address());

  auto spec = testing::QuarterCarStudy(24, 10.0);
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto study = c.client().Create(*spec);
  ASSERT_TRUE(study.ok()) << study.status();
  auto events = b_client.Watch(study->id(), kStudyTimeout);
  ASSERT_TRUE(events.ok()) << events.status();
  // The first event is the study before it ended (it runs for over a second), the last its
  // end: the watch followed it rather than answering once.
  ASSERT_GE(events->size(), 2u);
  EXPECT_NE(events->front().state(), v1::COMPLETED);
  EXPECT_EQ(events->back().state(), v1::COMPLETED) << events->back().message();
  EXPECT_EQ(events->back().evaluations_done(), 2400);
  for (size_t i = 1; i < events->size(); ++i) {
    EXPECT_GE((*events)[i].evaluations_done(), (*events)[i - 1].evaluations_done());
  }
  auto store = storage::PostgresStudyStore::Connect(c.db(), {});
  ASSERT_TRUE(store.ok()) << store.status();
  std::optional<storage::Lease> held = LeaseOf(**store, study->id());
  ASSERT_TRUE(held.has_value());
  EXPECT_EQ(held->holder, "replica-a");  // b watched; a ran it throughout
  std::cout << events->size() << " events through the other replica\n";
}

}  // namespace
}  // namespace sprung
