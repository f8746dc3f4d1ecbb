// Coordinator faults and cancellation with real processes: the coordinator SIGKILLed while
// two studies run (one study killed mid-generation is tests/study_integration_test.cc's
// ACoordinatorKilledMidStudyResumesAndEndsWithTheSameFront), and CancelStudy on a running
// and on a waiting study.
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/support/reliability/study_checks.h"
#include "tests/support/reliability/study_cluster.h"

namespace sprung {
namespace {

using testing::StudyCluster;

constexpr absl::Duration kStudyTimeout = absl::Minutes(2);

// Whole generations of 100, each once, and as many rows as the study reports done.
void ExpectConsistent(const testing::StoredEvaluations& stored, const v1::Study& study) {
  EXPECT_EQ(stored.rows, study.evaluations_done());
  EXPECT_EQ(static_cast<int64_t>(stored.ids.size()), stored.rows) << "duplicated evaluations";
  EXPECT_EQ(static_cast<int>(stored.per_generation.size()), study.generation() + 1);
  for (const auto& [g, n] : stored.per_generation) EXPECT_EQ(n, 100) << "generation " << g;
}

TEST(ReliabilityCoordinator, TwoStudiesRunningWhenTheCoordinatorIsKilledBothFinishAfterRestart) {
  auto cluster = StudyCluster::Start({});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  auto a_spec = testing::QuarterCarStudy(8);
  auto b_spec = testing::QuarterCarStudy(6);
  ASSERT_TRUE(a_spec.ok() && b_spec.ok());
  b_spec->set_seed(7);
  auto a = c.client().Create(*a_spec);
  auto b = c.client().Create(*b_spec);
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_TRUE(b.ok()) << b.status();
  ASSERT_TRUE(testing::WaitForGeneration(c.client(), a->id(), 1, kStudyTimeout).ok());
  ASSERT_TRUE(testing::WaitForGeneration(c.client(), b->id(), 1, kStudyTimeout).ok());
  auto a_mid = c.client().Get(a->id());
  auto b_mid = c.client().Get(b->id());
  ASSERT_TRUE(a_mid.ok() && b_mid.ok());
  ASSERT_TRUE(c.KillCoordinator().ok());
  // Both were mid-way when it died, so the restart has real work to resume.
  ASSERT_LT(a_mid->generation(), 7);
  ASSERT_LT(b_mid->generation(), 5);

  ASSERT_TRUE(c.StartCoordinator().ok());
  for (const auto& [id, generations] : {std::pair{a->id(), 8}, std::pair{b->id(), 6}}) {
    auto done = testing::WaitUntilFinished(c.client(), id, kStudyTimeout);
    ASSERT_TRUE(done.ok()) << done.status();
    EXPECT_EQ(done->state(), v1::COMPLETED) << done->message();
    EXPECT_EQ(done->evaluations_done(), generations * 100);
    EXPECT_EQ(done->generation(), generations - 1);
    auto stored = testing::ReadStoredEvaluations(c.db(), id);
    ASSERT_TRUE(stored.ok()) << stored.status();
    ExpectConsistent(*stored, *done);
  }
}

TEST(ReliabilityCoordinator, CancellingARunningStudyKeepsWholeGenerationsAndEndsTheWatch) {
  auto cluster = StudyCluster::Start({});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  auto spec = testing::QuarterCarStudy(40);
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto study = c.client().Create(*spec);
  ASSERT_TRUE(study.ok()) << study.status();
  testing::WatchRecorder watch(c.coordinator()->address(), study->id(), kStudyTimeout);
  ASSERT_TRUE(testing::WaitForGeneration(c.client(), study->id(), 2, kStudyTimeout).ok());

  auto cancelled = c.client().Cancel(study->id());
  ASSERT_TRUE(cancelled.ok()) << cancelled.status();
  auto done = testing::WaitUntilFinished(c.client(), study->id(), absl::Seconds(30));
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->state(), v1::CANCELLED) << done->message();
  EXPECT_LT(done->evaluations_done(), 4000);
  ASSERT_TRUE(watch.Join().ok());
  ASSERT_FALSE(watch.events().empty());
  EXPECT_EQ(watch.events().back().state(), v1::CANCELLED);

  // Nothing is written after the cancellation, and what was written is whole generations.
  absl::SleepFor(absl::Seconds(1));
  auto later = c.client().Get(study->id());
  ASSERT_TRUE(later.ok()) << later.status();
  EXPECT_EQ(later->evaluations_done(), done->evaluations_done());
  auto stored = testing::ReadStoredEvaluations(c.db(), study->id());
  ASSERT_TRUE(stored.ok()) << stored.status();
  ExpectConsistent(*stored, *later);
  // A second cancel of a finished study changes nothing.
  auto again = c.client().Cancel(study->id());
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_EQ(again->state(), v1::CANCELLED);
}

TEST(ReliabilityCoordinator, AStudyWaitingForWorkersCanBeCancelled) {
  auto cluster = StudyCluster::Start({});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  auto spec = testing::QuarterCarStudy(20);
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto study = c.client().Create(*spec);
  ASSERT_TRUE(study.ok()) << study.status();
  ASSERT_TRUE(testing::WaitForGeneration(c.client(), study->id(), 1, kStudyTimeout).ok());
  ASSERT_TRUE(c.KillWorker(0).ok());
  ASSERT_TRUE(c.KillWorker(1).ok());
  ASSERT_TRUE(testing::WaitForStudy(
                  c.client(), study->id(),
                  [](const v1::Study& s) { return s.state() == v1::WAITING; }, absl::Seconds(30))
                  .ok());
  auto cancelled = c.client().Cancel(study->id());
  ASSERT_TRUE(cancelled.ok()) << cancelled.status();
  auto done = testing::WaitUntilFinished(c.client(), study->id(), absl::Seconds(30));
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->state(), v1::CANCELLED) << done->message();
  auto stored = testing::ReadStoredEvaluations(c.db(), study->id());
  ASSERT_TRUE(stored.ok()) << stored.status();
  ExpectConsistent(*stored, *done);
}

}  // namespace
}  // namespace sprung
