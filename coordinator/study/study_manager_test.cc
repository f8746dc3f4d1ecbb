// StudyManager with leases: two managers ("replicas") sharing one in-memory store. A study runs
// on the replica that holds its lease; when the holder shuts down, or another replica takes
// the lease while the holder still runs, the study ends on the new holder with every
// evaluation stored once and the front of an uninterrupted run. (Processes and PostgreSQL:
// tests/, issue 19.)
#include "coordinator/study/study_manager.h"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <thread>

#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/study/testing/zdt1_plan.h"
#include "storage/memory/memory_study_store.h"

namespace sprung::coordinator {
namespace {

using std::chrono::milliseconds;
using storage::StudyState;

constexpr int kGenerations = 400;  // long enough to be running when the test moves it

std::unique_ptr<StudyPlan> Plan() {
  return testing::Zdt1Plan("s", {.generations = kGenerations, .batch_size = 4});
}

void CreateStudy(storage::StudyStore& store) {
  storage::StudyRecord r;
  r.id = "s";
  r.name = "zdt1";
  r.owner = "test";
  r.evaluations_total = Plan()->evaluations_total;
  ASSERT_TRUE(store.CreateStudy(r).ok());
}

Progress Initial() {
  Progress p;
  p.study_id = "s";
  return p;
}

LeaseOptions Replica(const std::string& name) { return LeaseOptions{name, milliseconds(300)}; }

// Waits until the stored study has committed `generation` (for 60 s at most).
void WaitForGeneration(storage::StudyStore& store, int generation) {
  for (int i = 0; i < 6000 && store.GetStudy("s")->generation < generation; ++i) {
    std::this_thread::sleep_for(milliseconds(10));
  }
  ASSERT_GE(store.GetStudy("s")->generation, generation);
}

void WaitUntilFinished(storage::StudyStore& store) {
  for (int i = 0; i < 12000; ++i) {
    const StudyState s = store.GetStudy("s")->state;
    if (s == StudyState::kCompleted || s == StudyState::kFailed) return;
    std::this_thread::sleep_for(milliseconds(10));
  }
  FAIL() << "study did not finish";
}

// The final front of the study run without interruption on one manager without leases.
std::vector<int64_t> UninterruptedFront() {
  storage::MemoryStudyStore store;
  CreateStudy(store);
  InProcessEvaluator evaluator(2);
  StudyManager manager(&store, &evaluator);
  EXPECT_TRUE(manager.Launch(Plan(), Initial()).ok());
  WaitUntilFinished(store);
  return (*store.GetFront("s", std::nullopt))->eval_ids;
}

// Every evaluation of the budget stored exactly once (the store keys them by id; the count
// of rows written must match).
void ExpectEveryEvaluationOnce(storage::MemoryStudyStore& store) {
  const int64_t total = Plan()->evaluations_total;
  auto rows = store.ListEvaluations("s", {});
  ASSERT_TRUE(rows.ok());
  ASSERT_EQ(static_cast<int64_t>(rows->size()), total);
  for (int64_t i = 0; i < total; ++i) EXPECT_EQ((*rows)[i].eval_id, i);
  EXPECT_EQ(store.GetStudy("s")->evaluations_done, total);
}

TEST(StudyManagerLeases, AStudyRunsOnItsHolderAndMovesWhenTheHolderShutsDown) {
  const std::vector<int64_t> reference = UninterruptedFront();
  storage::MemoryStudyStore store;
  CreateStudy(store);
  InProcessEvaluator evaluator(2);
  auto a = std::make_unique<StudyManager>(&store, &evaluator, RunnerOptions{}, Replica("a"));
  StudyManager b(&store, &evaluator, RunnerOptions{}, Replica("b"));
  b.SetAdopter([&] {  // as the service's ResumeUnfinished: unfinished studies only
    const StudyState state = store.GetStudy("s")->state;
    if (state != StudyState::kCompleted && !b.Running("s")) (void)b.Launch(Plan(), Initial());
  });
  ASSERT_TRUE(a->Launch(Plan(), Initial()).ok());
  const absl::Status held = b.Launch(Plan(), Initial());
  EXPECT_EQ(held.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(held.message().find("leased to a"), absl::string_view::npos) << held.message();

  WaitForGeneration(store, 20);
  a.reset();  // shuts down: its runner stops, its lease is released
  WaitUntilFinished(store);
  EXPECT_EQ(store.GetStudy("s")->state, StudyState::kCompleted);
  ExpectEveryEvaluationOnce(store);
  EXPECT_EQ((*store.GetFront("s", std::nullopt))->eval_ids, reference);
  EXPECT_EQ(store.ListLeases()->at(0).holder, "b");
}

// The holder keeps running, unaware, while its lease is taken (as if it had been paused past
// its expiry): its next commit is refused, its runner stops writing, and the new holder
// finishes the study from the last checkpoint.
TEST(StudyManagerLeases, AHolderWhoseLeaseWasTakenStopsAtItsNextCommitAndWritesNothingMore) {
  const std::vector<int64_t> reference = UninterruptedFront();
  storage::MemoryStudyStore store;
  CreateStudy(store);
  InProcessEvaluator evaluator(2);
  StudyManager a(&store, &evaluator, RunnerOptions{}, Replica("a"));
  StudyManager b(&store, &evaluator, RunnerOptions{}, Replica("b"));
  ASSERT_TRUE(a.Launch(Plan(), Initial()).ok());
  WaitForGeneration(store, 20);
  // Taken from under a: released behind its back, then b launches it.
  const storage::Lease taken = store.ListLeases()->at(0);
  ASSERT_TRUE(store.ReleaseLease(taken).ok());
  ASSERT_TRUE(b.Launch(Plan(), Initial()).ok());
  EXPECT_EQ(store.ListLeases()->at(0).epoch, taken.epoch + 1);
  WaitUntilFinished(store);
  EXPECT_FALSE(a.Running("s"));
  EXPECT_EQ(store.GetStudy("s")->state, StudyState::kCompleted);
  ExpectEveryEvaluationOnce(store);
  EXPECT_EQ((*store.GetFront("s", std::nullopt))->eval_ids, reference);
}

// A cancel that reached another replica is only a stored state: the holder sees it at its
// next renewal and stops without writing over it.
TEST(StudyManagerLeases, TheHolderStopsAStudyCancelledThroughAnotherReplica) {
  storage::MemoryStudyStore store;
  CreateStudy(store);
  InProcessEvaluator evaluator(1);
  auto plan = testing::Zdt1Plan("s", {.generations = 1000000, .batch_size = 4});
  StudyManager a(&store, &evaluator, RunnerOptions{}, Replica("a"));
  ASSERT_TRUE(a.Launch(std::move(plan), Initial()).ok());
  WaitForGeneration(store, 5);
  ASSERT_TRUE(store.UpdateStudyState("s", StudyState::kCancelled, "cancelled by request").ok());
  for (int i = 0; i < 500 && a.Running("s"); ++i) std::this_thread::sleep_for(milliseconds(10));
  EXPECT_FALSE(a.Running("s"));
  const int64_t done = store.GetStudy("s")->evaluations_done;
  std::this_thread::sleep_for(milliseconds(300));
  EXPECT_EQ(store.GetStudy("s")->evaluations_done, done);
  EXPECT_EQ(store.GetStudy("s")->state, StudyState::kCancelled);
  EXPECT_EQ(store.GetStudy("s")->message, "cancelled by request");
}

}  // namespace
}  // namespace sprung::coordinator
