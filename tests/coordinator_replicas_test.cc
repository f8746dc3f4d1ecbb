// Two coordinator replicas on one PostgreSQL (issue 19; docs/operations.md, "Several
// coordinators"), as real processes with two real workers: a study runs on the replica that
// took its lease, the other leaves it alone, and when the holder is SIGKILLed the other
// resumes it within about the lease time; it completes with every evaluation stored once and
// the front of an uninterrupted run.
#include <csignal>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"
#include "storage/postgres/postgres_study_store.h"
#include "tests/support/coordinator_process.h"
#include "tests/support/reliability/replicas.h"
#include "tests/support/reliability/study_checks.h"
#include "tests/support/reliability/study_cluster.h"

namespace sprung {
namespace {

using testing::StudyCluster;

constexpr absl::Duration kStudyTimeout = absl::Minutes(2);

using testing::LeaseOf;

// Replica a (the cluster's coordinator) and replica b on one database and two workers, and the
// front of the quarter-car study run once without faults (through b), which a hurt run must
// reproduce.
class TwoReplicas : public ::testing::Test {
 protected:
  void SetUp() override {
    auto spec = testing::QuarterCarStudy(8);
    ASSERT_TRUE(spec.ok()) << spec.status();
    spec_ = *spec;
    auto cluster =
        StudyCluster::Start({.workers = 2, .coordinator_args = testing::ReplicaArgs("replica-a")});
    ASSERT_TRUE(cluster.ok()) << cluster.status();
    cluster_ = std::move(*cluster);
    auto b = testing::StartReplica(*cluster_, "replica-b");
    ASSERT_TRUE(b.ok()) << b.status();
    b_ = std::move(*b);
    b_client_ = std::make_unique<cli::StudiesClient>(b_->address());
    auto store = storage::PostgresStudyStore::Connect(cluster_->db(), {});
    ASSERT_TRUE(store.ok()) << store.status();
    store_ = std::move(*store);
    auto reference = testing::UninterruptedFront(*b_client_, spec_, kStudyTimeout);
    ASSERT_TRUE(reference.ok()) << reference.status();
    reference_ = std::move(*reference);
  }

  // The replica that holds a study, and the other one.
  struct Roles {
    std::string holder;
    testing::ChildProcess* holder_process = nullptr;
    std::string other;
    cli::StudiesClient* other_client = nullptr;
  };
  // Submits the study through a and waits for its first generation: it is placed on either
  // replica (both run nothing), and the test hurts whichever holds it.
  void StartStudy(std::string* id, Roles* roles) {
    auto study = cluster_->client().Create(spec_);
    ASSERT_TRUE(study.ok()) << study.status();
    *id = study->id();
    ASSERT_TRUE(testing::WaitForGeneration(*b_client_, *id, 1, kStudyTimeout).ok());
    std::optional<storage::Lease> held = LeaseOf(*store_, *id);
    ASSERT_TRUE(held.has_value());
    EXPECT_EQ(held->epoch, 1);
    const bool a_holds = held->holder == "replica-a";
    roles->holder = held->holder;
    roles->holder_process = a_holds ? &cluster_->coordinator()->process() : &b_->process();
    roles->other = a_holds ? "replica-b" : "replica-a";
    roles->other_client = a_holds ? b_client_.get() : &cluster_->client();
  }
  // Waits up to 15 s for `holder` to hold the study; its lease then, or nullopt.
  std::optional<storage::Lease> WaitForHolder(const std::string& id, const std::string& holder) {
    const absl::Time until = absl::Now() + absl::Seconds(15);
    while (absl::Now() < until) {
      std::optional<storage::Lease> held = LeaseOf(*store_, id);
      if (held.has_value() && held->holder == holder) return held;
      absl::SleepFor(absl::Milliseconds(50));
    }
    return std::nullopt;
  }

  v1::StudySpec spec_;
  std::unique_ptr<StudyCluster> cluster_;
  std::unique_ptr<testing::CoordinatorProcess> b_;
  std::unique_ptr<cli::StudiesClient> b_client_;
  std::unique_ptr<storage::PostgresStudyStore> store_;
  testing::Front reference_;
};

TEST_F(TwoReplicas, AKilledHoldersStudyIsResumedByTheOtherReplicaWithEveryEvaluationOnce) {
  std::string id;
  Roles roles;
  ASSERT_NO_FATAL_FAILURE(StartStudy(&id, &roles));
  auto mid = roles.other_client->Get(id);  // any replica answers for any study
  ASSERT_TRUE(mid.ok()) << mid.status();
  ASSERT_LT(mid->generation(), 7);  // mid-way: the other replica has work to resume

  ASSERT_TRUE(roles.holder_process->Signal(SIGKILL).ok());
  const absl::Time killed = absl::Now();
  std::optional<storage::Lease> held = WaitForHolder(id, roles.other);
  ASSERT_TRUE(held.has_value()) << "not taken over in 15 s";
  EXPECT_EQ(held->epoch, 2);
  std::cout << "taken over " << absl::ToDoubleSeconds(absl::Now() - killed)
            << " s after the kill (lease 2 s)\n";
  cli::StudiesClient& client = *roles.other_client;
  auto done = testing::WaitUntilFinished(client, id, kStudyTimeout);
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->state(), v1::COMPLETED) << done->message();
  EXPECT_EQ(done->evaluations_done(), 800);
  auto stored = testing::ReadStoredEvaluations(cluster_->db(), id);
  ASSERT_TRUE(stored.ok()) << stored.status();
  EXPECT_EQ(stored->rows, 800);
  EXPECT_EQ(static_cast<int64_t>(stored->ids.size()), stored->rows) << "duplicated evaluations";
  auto front = testing::FinalFront(client, id);
  ASSERT_TRUE(front.ok()) << front.status();
  EXPECT_EQ(*front, reference_);
}

// Split brain: the holder is paused (SIGSTOP) past its lease, the other replica takes the
// study over, and the holder wakes (SIGCONT) still believing it runs the study. Its keeper's
// renewal or its next commit is refused by the fencing epoch; it lets go, keeps serving, and
// the study ends as an uninterrupted run would, every evaluation stored once.
TEST_F(TwoReplicas, APausedHolderThatWakesAfterATakeoverIsFencedOffAndLetsGo) {
  std::string id;
  Roles roles;
  ASSERT_NO_FATAL_FAILURE(StartStudy(&id, &roles));
  testing::ChildProcess& holder = *roles.holder_process;
  const std::string& other = roles.other;
  cli::StudiesClient& other_client = *roles.other_client;

  // Paused wherever it is, inside a commit too: the server ends a transaction left idle, so
  // the lease row it holds does not block the takeover.
  ASSERT_TRUE(holder.Signal(SIGSTOP).ok());
  std::optional<storage::Lease> held = WaitForHolder(id, other);
  if (!held.has_value()) (void)holder.Signal(SIGCONT);
  ASSERT_TRUE(held.has_value()) << "not taken over in 15 s";
  EXPECT_EQ(held->epoch, 2);
  ASSERT_TRUE(holder.Signal(SIGCONT).ok());

  // The woken holder notices within a keeper round (1 s) and says why it let go.
  const absl::Time woke = absl::Now();
  bool let_go = false;
  while (!let_go && absl::Now() - woke < absl::Seconds(10)) {
    const std::string log = holder.ReadStderr();
    let_go = log.find("lease lost: study " + id + " is now leased to " + other) !=
             std::string::npos;
    if (!let_go) absl::SleepFor(absl::Milliseconds(100));
  }
  EXPECT_TRUE(let_go) << holder.StderrTail();

  auto done = testing::WaitUntilFinished(other_client, id, kStudyTimeout);
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->state(), v1::COMPLETED) << done->message();
  EXPECT_TRUE(holder.IsRunning());  // it let go of the study, not of its work
  auto stored = testing::ReadStoredEvaluations(cluster_->db(), id);
  ASSERT_TRUE(stored.ok()) << stored.status();
  EXPECT_EQ(stored->rows, 800);
  EXPECT_EQ(static_cast<int64_t>(stored->ids.size()), stored->rows) << "duplicated evaluations";
  for (const auto& [generation, rows] : stored->per_generation) {
    EXPECT_EQ(rows, 100) << "generation " << generation;
  }
  EXPECT_EQ(LeaseOf(*store_, id)->epoch, 2);  // never taken back by the woken one
  auto front = testing::FinalFront(other_client, id);
  ASSERT_TRUE(front.ok()) << front.status();
  EXPECT_EQ(*front, reference_);
}

// WatchStudy on the replica that does not run the study follows it through the stored record
// to the end, instead of answering one event: behind a load balancer the watch may reach any
// replica.
TEST(CoordinatorReplicas, WatchingOnTheOtherReplicaFollowsTheStudyToItsEnd) {
  auto cluster =
      StudyCluster::Start({.workers = 2, .coordinator_args = testing::ReplicaArgs("replica-a")});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  auto b = testing::StartReplica(c, "replica-b");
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
