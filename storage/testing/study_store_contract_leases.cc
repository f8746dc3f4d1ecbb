// The StudyStore contract, part 3: leases and fenced commits (study_store.h, Lease). Expiry is
// tested only in the direction time cannot undo: a lease that must still run is given an hour,
// one that must have expired a few milliseconds and then a wait far longer.
#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "gmock/gmock.h"
#include "storage/testing/study_store_contract.h"

namespace sprung::storage::contract {
namespace {

using ::testing::HasSubstr;
using std::chrono::milliseconds;

constexpr milliseconds kHour{3600 * 1000};
constexpr milliseconds kBlink{20};

int64_t NowMs() {
  return std::chrono::duration_cast<milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// A lease given kBlink, then waited out.
void WaitOut() { std::this_thread::sleep_for(milliseconds(300)); }

TEST_P(StudyStoreContract, AFreeStudyIsLeasedAtEpochOneAndItsHolderKeepsTheEpochWhenRenewing) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  const int64_t before = NowMs();
  absl::StatusOr<Lease> a = store_->AcquireLease("s1", "replica-a", kHour);
  ASSERT_TRUE(a.ok()) << a.status();
  EXPECT_EQ(a->study_id, "s1");
  EXPECT_EQ(a->holder, "replica-a");
  EXPECT_EQ(a->epoch, 1);
  // The store's clock (the database's) and this one are the same machine's, within a minute.
  EXPECT_NEAR(static_cast<double>(a->expires_at_ms), static_cast<double>(before + kHour.count()),
              60e3);

  absl::StatusOr<Lease> again = store_->AcquireLease("s1", "replica-a", kHour);
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_EQ(again->epoch, 1);
  EXPECT_GE(again->expires_at_ms, a->expires_at_ms);
  absl::StatusOr<Lease> renewed = store_->RenewLease(*again, 2 * kHour);
  ASSERT_TRUE(renewed.ok()) << renewed.status();
  EXPECT_EQ(renewed->epoch, 1);
  EXPECT_GT(renewed->expires_at_ms, again->expires_at_ms);

  absl::StatusOr<std::vector<Lease>> all = store_->ListLeases();
  ASSERT_TRUE(all.ok()) << all.status();
  ASSERT_EQ(all->size(), 1u);
  EXPECT_EQ((*all)[0].holder, "replica-a");
  EXPECT_EQ((*all)[0].expires_at_ms, renewed->expires_at_ms);
}

TEST_P(StudyStoreContract, AnotherHolderIsRefusedWhileTheLeaseRunsAndTakesOverAtANewEpochAfter) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  absl::StatusOr<Lease> a = store_->AcquireLease("s1", "replica-a", kHour);
  ASSERT_TRUE(a.ok()) << a.status();
  absl::StatusOr<Lease> refused = store_->AcquireLease("s1", "replica-b", kHour);
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(refused.status().message(), HasSubstr("study s1 is leased to replica-a (epoch 1) until"));

  // Released: taken at once, at the next epoch.
  ASSERT_TRUE(store_->ReleaseLease(*a).ok());
  absl::StatusOr<Lease> b = store_->AcquireLease("s1", "replica-b", kBlink);
  ASSERT_TRUE(b.ok()) << b.status();
  EXPECT_EQ(b->epoch, 2);
  // Expired: the same.
  WaitOut();
  absl::StatusOr<Lease> c = store_->AcquireLease("s1", "replica-c", kHour);
  ASSERT_TRUE(c.ok()) << c.status();
  EXPECT_EQ(c->epoch, 3);
  EXPECT_EQ(store_->ListLeases()->at(0).holder, "replica-c");
}

TEST_P(StudyStoreContract, AHolderWhoseLeaseExpiredUnclaimedRenewsItAtItsOwnEpoch) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  absl::StatusOr<Lease> a = store_->AcquireLease("s1", "replica-a", kBlink);
  ASSERT_TRUE(a.ok()) << a.status();
  WaitOut();
  absl::StatusOr<Lease> renewed = store_->RenewLease(*a, kHour);
  ASSERT_TRUE(renewed.ok()) << renewed.status();
  EXPECT_EQ(renewed->epoch, 1);
  EXPECT_EQ(store_->AcquireLease("s1", "replica-b", kHour).status().code(),
            absl::StatusCode::kFailedPrecondition);
}

TEST_P(StudyStoreContract, AFencedCommitIsStoredOnlyWhileItsHolderKeepsTheStudy) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  // Never leased: a fenced commit is refused, an unfenced one (one coordinator) stored.
  GenerationCommit early = MakeCommit("s1", 0, 0, 2);
  early.lease = Lease{"s1", "replica-a", 1, 0};
  absl::Status none = store_->CommitGeneration(early);
  EXPECT_EQ(none.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(none.message(), HasSubstr("lease lost: study s1 has no lease"));
  early.lease.reset();
  ASSERT_TRUE(store_->CommitGeneration(early).ok());

  absl::StatusOr<Lease> a = store_->AcquireLease("s1", "replica-a", kBlink);
  ASSERT_TRUE(a.ok()) << a.status();
  GenerationCommit mine = MakeCommit("s1", 1, 10, 2);
  mine.lease = *a;
  WaitOut();  // expired but unclaimed: the holder may still write
  ASSERT_TRUE(store_->CommitGeneration(mine).ok());

  absl::StatusOr<Lease> b = store_->AcquireLease("s1", "replica-b", kHour);
  ASSERT_TRUE(b.ok()) << b.status();
  GenerationCommit stale = MakeCommit("s1", 2, 20, 3);
  stale.lease = *a;
  stale.state = GenerationCommit::StateChange{StudyState::kCompleted, "done"};
  const absl::Status lost = store_->CommitGeneration(stale);
  EXPECT_EQ(lost.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(lost.message(), HasSubstr("lease lost: study s1 is now leased to replica-b (epoch 2)"));
  EXPECT_THAT(lost.message(), HasSubstr("replica-a had epoch 1"));
  absl::StatusOr<StudyRecord> study = store_->GetStudy("s1");
  ASSERT_TRUE(study.ok());
  EXPECT_EQ(study->evaluations_done, 4);  // nothing of the stale commit
  EXPECT_EQ(study->generation, 1);
  EXPECT_NE(study->state, StudyState::kCompleted);

  stale.lease = *b;
  ASSERT_TRUE(store_->CommitGeneration(stale).ok());
  EXPECT_EQ(store_->GetStudy("s1")->evaluations_done, 7);
}

TEST_P(StudyStoreContract, ALostLeaseCannotBeRenewedAndItsReleaseLeavesTheNewHolderAlone) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  absl::StatusOr<Lease> a = store_->AcquireLease("s1", "replica-a", kBlink);
  ASSERT_TRUE(a.ok()) << a.status();
  WaitOut();
  absl::StatusOr<Lease> b = store_->AcquireLease("s1", "replica-b", kHour);
  ASSERT_TRUE(b.ok()) << b.status();
  absl::StatusOr<Lease> renewed = store_->RenewLease(*a, kHour);
  EXPECT_EQ(renewed.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(renewed.status().message(), HasSubstr("now leased to replica-b (epoch 2)"));
  EXPECT_TRUE(store_->ReleaseLease(*a).ok());
  const std::vector<Lease> all = *store_->ListLeases();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].holder, "replica-b");
  EXPECT_EQ(all[0].expires_at_ms, b->expires_at_ms);
}

TEST_P(StudyStoreContract, ALeasedStateWriteIsRefusedAfterATakeoverAndNeverLeavesAnEndedState) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  absl::StatusOr<Lease> a = store_->AcquireLease("s1", "replica-a", kBlink);
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_TRUE(store_->UpdateLeasedStudyState(*a, StudyState::kRunning, "running").ok());
  EXPECT_EQ(store_->GetStudy("s1")->state, StudyState::kRunning);
  WaitOut();
  absl::StatusOr<Lease> b = store_->AcquireLease("s1", "replica-b", kHour);
  ASSERT_TRUE(b.ok()) << b.status();
  const absl::Status stale = store_->UpdateLeasedStudyState(*a, StudyState::kFailed, "boom");
  EXPECT_EQ(stale.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(stale.message(), HasSubstr("lease lost: study s1 is now leased to replica-b"));
  EXPECT_EQ(store_->GetStudy("s1")->state, StudyState::kRunning);

  // Cancelled through another replica (an unleased write): the holder's writes keep it so,
  // and so does the state change of its fenced commit, whose evaluations are stored.
  ASSERT_TRUE(store_->UpdateStudyState("s1", StudyState::kCancelled, "cancelled by request").ok());
  EXPECT_TRUE(store_->UpdateLeasedStudyState(*b, StudyState::kWaiting, "no worker").ok());
  GenerationCommit late = MakeCommit("s1", 0, 0, 2);
  late.lease = *b;
  late.state = GenerationCommit::StateChange{StudyState::kRunning, "running"};
  ASSERT_TRUE(store_->CommitGeneration(late).ok());
  absl::StatusOr<StudyRecord> study = store_->GetStudy("s1");
  ASSERT_TRUE(study.ok());
  EXPECT_EQ(study->state, StudyState::kCancelled);
  EXPECT_EQ(study->message, "cancelled by request");
  EXPECT_EQ(study->evaluations_done, 2);
  EXPECT_EQ(store_->UpdateLeasedStudyState(Lease{"nope", "x", 1, 0}, StudyState::kRunning, "")
                .code(),
            absl::StatusCode::kNotFound);
}

TEST_P(StudyStoreContract, LeaseRequestsNameWhatIsWrong) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  EXPECT_EQ(store_->AcquireLease("nope", "replica-a", kHour).status().code(),
            absl::StatusCode::kNotFound);
  absl::StatusOr<Lease> no_holder = store_->AcquireLease("s1", "", kHour);
  EXPECT_EQ(no_holder.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(no_holder.status().message(), HasSubstr("holder"));
  absl::StatusOr<Lease> no_time = store_->AcquireLease("s1", "replica-a", milliseconds(0));
  EXPECT_EQ(no_time.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(no_time.status().message(), HasSubstr("ttl must be > 0 ms, is 0 ms"));
  EXPECT_TRUE(store_->ListLeases()->empty());
}

// Replicas racing for a free study: exactly one wins.
TEST_P(StudyStoreContract, OfEightHoldersRacingForAFreeStudyExactlyOneGetsIt) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  std::atomic<int> won{0};
  std::atomic<int> refused{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i) {
    threads.emplace_back([&, i] {
      absl::StatusOr<Lease> l = store_->AcquireLease("s1", "replica-" + std::to_string(i), kHour);
      if (l.ok()) {
        ++won;
      } else if (l.status().code() == absl::StatusCode::kFailedPrecondition) {
        ++refused;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(won.load(), 1);
  EXPECT_EQ(refused.load(), 7);
  EXPECT_EQ(store_->ListLeases()->at(0).epoch, 1);
}

// A fenced analysis or decision is stored only while its holder keeps the study.
TEST_P(StudyStoreContract, FencedAnalysesAndDecisionsAreRefusedOnceAnotherReplicaHoldsTheStudy) {
  ASSERT_TRUE(store_->CreateStudy(MakeStudy("s1")).ok());
  absl::StatusOr<Lease> a = store_->AcquireLease("s1", "replica-a", kBlink);
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_TRUE(store_->SaveLeasedAnalysis(*a, "doe", R"({"rows": 1})").ok());
  ASSERT_TRUE(store_->SaveLeasedDecision(*a, "topsis", "{}", "[1]").ok());
  WaitOut();
  absl::StatusOr<Lease> b = store_->AcquireLease("s1", "replica-b", kHour);
  ASSERT_TRUE(b.ok()) << b.status();

  const absl::Status analysis = store_->SaveLeasedAnalysis(*a, "doe", R"({"rows": 2})");
  EXPECT_EQ(analysis.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(analysis.message(), HasSubstr("lease lost: study s1 is now leased to replica-b"));
  const absl::Status decision = store_->SaveLeasedDecision(*a, "topsis", "{}", "[2]");
  EXPECT_EQ(decision.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(decision.message(), HasSubstr("lease lost"));
  ASSERT_TRUE(store_->SaveLeasedAnalysis(*b, "sweep", R"({"rows": 3})").ok());

  auto analyses = store_->ListAnalyses("s1");
  ASSERT_TRUE(analyses.ok()) << analyses.status();
  ASSERT_EQ(analyses->size(), 2u);
  EXPECT_EQ((*analyses)[0].first, "doe");
  EXPECT_EQ((*analyses)[1].first, "sweep");
  EXPECT_EQ(store_->ListDecisions("s1")->size(), 1u);
  // Bad JSON is still refused first, naming what it is, under a held lease too.
  EXPECT_EQ(store_->SaveLeasedAnalysis(*b, "doe", "not json").code(),
            absl::StatusCode::kInvalidArgument);
}

// Replicas announce themselves for a time; only those whose announcement runs are listed.
TEST_P(StudyStoreContract, AnnouncedReplicasAreListedUntilTheyExpireOrWithdraw) {
  ASSERT_TRUE(store_->AnnounceReplica("replica-b", kHour).ok());
  ASSERT_TRUE(store_->AnnounceReplica("replica-a", kHour).ok());
  ASSERT_TRUE(store_->AnnounceReplica("replica-c", kBlink).ok());
  WaitOut();
  absl::StatusOr<std::vector<ReplicaRecord>> live = store_->ListReplicas();
  ASSERT_TRUE(live.ok()) << live.status();
  ASSERT_EQ(live->size(), 2u);  // c expired
  EXPECT_EQ((*live)[0].holder, "replica-a");
  EXPECT_EQ((*live)[1].holder, "replica-b");
  EXPECT_NEAR(static_cast<double>((*live)[0].expires_at_ms),
              static_cast<double>(NowMs() + kHour.count()), 60e3);

  ASSERT_TRUE(store_->AnnounceReplica("replica-c", kHour).ok());  // back: announced again
  ASSERT_TRUE(store_->WithdrawReplica("replica-a").ok());
  ASSERT_TRUE(store_->WithdrawReplica("never-announced").ok());
  live = store_->ListReplicas();
  ASSERT_TRUE(live.ok()) << live.status();
  ASSERT_EQ(live->size(), 2u);
  EXPECT_EQ((*live)[0].holder, "replica-b");
  EXPECT_EQ((*live)[1].holder, "replica-c");

  const absl::Status no_holder = store_->AnnounceReplica("", kHour);
  EXPECT_EQ(no_holder.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(no_holder.message(), HasSubstr("holder"));
  EXPECT_EQ(store_->AnnounceReplica("replica-d", milliseconds(-5)).code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(store_->ListReplicas()->size(), 2u);
}

}  // namespace
}  // namespace sprung::storage::contract
