// Worker faults with real processes: a worker SIGKILLed mid-study, a worker frozen with
// SIGSTOP (a hung peer), and every worker gone until new ones come up on the same ports.
// Each test starts its own PostgreSQL, workers and coordinator (tests/support/reliability).
#include <signal.h>

#include <iostream>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/support/reliability/study_checks.h"
#include "tests/support/reliability/study_cluster.h"

namespace sprung {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using testing::StudyCluster;

constexpr absl::Duration kStudyTimeout = absl::Minutes(2);

// Every generation stored whole and once: `per_generation` rows each, no id twice, none failed.
void ExpectWholeGenerations(const testing::StoredEvaluations& stored, int generations,
                            int per_generation) {
  EXPECT_EQ(stored.rows, int64_t{generations} * per_generation);
  EXPECT_EQ(static_cast<int64_t>(stored.ids.size()), stored.rows) << "duplicated evaluations";
  EXPECT_EQ(stored.failed, 0);
  EXPECT_EQ(static_cast<int>(stored.per_generation.size()), generations);
  for (const auto& [g, n] : stored.per_generation) EXPECT_EQ(n, per_generation) << "generation " << g;
}

TEST(ReliabilityWorkers, AWorkerKilledMidStudyLosesNothingAndTheFrontIsUnchanged) {
  auto cluster = StudyCluster::Start({});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  auto spec = testing::QuarterCarStudy(8);
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto reference = testing::UninterruptedFront(c.client(), *spec, kStudyTimeout);
  ASSERT_TRUE(reference.ok()) << reference.status();
  ASSERT_FALSE(reference->empty());

  auto study = c.client().Create(*spec);
  ASSERT_TRUE(study.ok()) << study.status();
  ASSERT_TRUE(testing::WaitForGeneration(c.client(), study->id(), 2, kStudyTimeout).ok());
  ASSERT_TRUE(c.KillWorker(1).ok());
  // Generations started after this point cannot have run on the dead worker.
  auto at_kill = c.client().Get(study->id());
  ASSERT_TRUE(at_kill.ok()) << at_kill.status();

  auto done = testing::WaitUntilFinished(c.client(), study->id(), kStudyTimeout);
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->state(), v1::COMPLETED) << done->message();
  EXPECT_EQ(done->evaluations_done(), 800);
  EXPECT_EQ(done->evaluations_total(), 800);

  auto stored = testing::ReadStoredEvaluations(c.db(), study->id());
  ASSERT_TRUE(stored.ok()) << stored.status();
  ExpectWholeGenerations(*stored, 8, 100);
  EXPECT_THAT(stored->workers, Contains(c.worker_address(1))) << "the killed worker never worked";
  // Stored G at the kill: G + 1 may have been committing and G + 2 evaluating already (a
  // generation's commit overlaps the next one's evaluation), so from G + 3 on.
  for (int g = at_kill->generation() + 3; g < 8; ++g) {
    EXPECT_EQ(stored->workers_per_generation[g], std::set<std::string>{c.worker_address(0)})
        << "generation " << g;
  }
  auto front = testing::FinalFront(c.client(), study->id());
  ASSERT_TRUE(front.ok()) << front.status();
  EXPECT_EQ(*front, *reference);
}

TEST(ReliabilityWorkers, AHungWorkerTimesOutItsBatchesGoElsewhereAndItWorksAgainWhenResumed) {
  // A 1 s deadline is many times what a batch of ten 2 s roads takes here.
  auto cluster = StudyCluster::Start(
      {.coordinator_args = {"--call-timeout", "1", "--worker-backoff-max", "0.5"}});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  auto spec = testing::QuarterCarStudy(8);
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto study = c.client().Create(*spec);
  ASSERT_TRUE(study.ok()) << study.status();
  ASSERT_TRUE(testing::WaitForGeneration(c.client(), study->id(), 1, kStudyTimeout).ok());
  ASSERT_TRUE(c.worker(1)->process().Signal(SIGSTOP).ok());
  const absl::Time stopped = absl::Now();
  auto at_stop = c.client().Get(study->id());
  ASSERT_TRUE(at_stop.ok()) << at_stop.status();

  auto done = testing::WaitUntilFinished(c.client(), study->id(), kStudyTimeout);
  const absl::Duration with_hung_worker = absl::Now() - stopped;
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->state(), v1::COMPLETED) << done->message();
  auto stored = testing::ReadStoredEvaluations(c.db(), study->id());
  ASSERT_TRUE(stored.ok()) << stored.status();
  ExpectWholeGenerations(*stored, 8, 100);
  // As above: G + 1 and G + 2 may have been under way at the stop.
  for (int g = at_stop->generation() + 3; g < 8; ++g) {
    EXPECT_EQ(stored->workers_per_generation[g], std::set<std::string>{c.worker_address(0)})
        << "generation " << g << " was answered by the frozen worker";
  }
  std::cout << "[ figures  ] " << (8 - at_stop->generation() - 1)
            << " generations finished in " << absl::FormatDuration(with_hung_worker)
            << " with one worker frozen (call timeout 1 s)\n";

  // Thawed, it answers again and the pool uses it: later studies run on both workers. On a
  // machine loaded by other tests a thawed worker's first calls can still miss the 1 s
  // deadline and put it back in backoff for one study, so up to three are run.
  ASSERT_TRUE(c.worker(1)->process().Signal(SIGCONT).ok());
  std::set<std::string> used;
  for (int attempt = 0; attempt < 3 && used.count(c.worker_address(1)) == 0; ++attempt) {
    auto again = c.client().Create(*spec);
    ASSERT_TRUE(again.ok()) << again.status();
    auto again_done = testing::WaitUntilFinished(c.client(), again->id(), kStudyTimeout);
    ASSERT_TRUE(again_done.ok()) << again_done.status();
    EXPECT_EQ(again_done->state(), v1::COMPLETED) << again_done->message();
    auto again_stored = testing::ReadStoredEvaluations(c.db(), again->id());
    ASSERT_TRUE(again_stored.ok()) << again_stored.status();
    ExpectWholeGenerations(*again_stored, 8, 100);
    used.insert(again_stored->workers.begin(), again_stored->workers.end());
  }
  EXPECT_EQ(used, (std::set<std::string>{c.worker_address(0), c.worker_address(1)}));
}

TEST(ReliabilityWorkers, WithEveryWorkerGoneTheStudyWaitsSayingWhyAndFinishesWhenTheyReturn) {
  auto cluster = StudyCluster::Start({.coordinator_args = {"--worker-backoff-max", "0.5"}});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  auto spec = testing::QuarterCarStudy(8);
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto reference = testing::UninterruptedFront(c.client(), *spec, kStudyTimeout);
  ASSERT_TRUE(reference.ok()) << reference.status();

  auto study = c.client().Create(*spec);
  ASSERT_TRUE(study.ok()) << study.status();
  testing::WatchRecorder watch(c.coordinator()->address(), study->id(), kStudyTimeout);
  ASSERT_TRUE(testing::WaitForGeneration(c.client(), study->id(), 2, kStudyTimeout).ok());
  ASSERT_TRUE(c.KillWorker(0).ok());
  ASSERT_TRUE(c.KillWorker(1).ok());
  const absl::Time killed = absl::Now();

  auto waiting = testing::WaitForStudy(
      c.client(), study->id(), [](const v1::Study& s) { return s.state() == v1::WAITING; },
      absl::Seconds(30));
  ASSERT_TRUE(waiting.ok()) << waiting.status();
  const absl::Duration to_waiting = absl::Now() - killed;
  EXPECT_THAT(waiting->message(), HasSubstr("no worker reachable"));
  // Nothing moves without workers: still waiting, at the same generation, a while later.
  absl::SleepFor(absl::Seconds(2));
  auto still = c.client().Get(study->id());
  ASSERT_TRUE(still.ok()) << still.status();
  EXPECT_EQ(still->state(), v1::WAITING);
  EXPECT_EQ(still->generation(), waiting->generation());

  ASSERT_TRUE(c.StartWorker(0).ok());
  ASSERT_TRUE(c.StartWorker(1).ok());
  const absl::Time returned = absl::Now();
  auto running = testing::WaitForStudy(
      c.client(), study->id(), [](const v1::Study& s) { return s.state() != v1::WAITING; },
      absl::Seconds(60));
  ASSERT_TRUE(running.ok()) << running.status();
  const absl::Duration to_running = absl::Now() - returned;
  std::cout << "[ figures  ] WAITING " << absl::FormatDuration(to_waiting)
            << " after the last worker died; running again "
            << absl::FormatDuration(to_running) << " after workers came back\n";

  auto done = testing::WaitUntilFinished(c.client(), study->id(), kStudyTimeout);
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->state(), v1::COMPLETED) << done->message();
  EXPECT_EQ(done->evaluations_done(), 800);
  auto stored = testing::ReadStoredEvaluations(c.db(), study->id());
  ASSERT_TRUE(stored.ok()) << stored.status();
  ExpectWholeGenerations(*stored, 8, 100);
  auto front = testing::FinalFront(c.client(), study->id());
  ASSERT_TRUE(front.ok()) << front.status();
  EXPECT_EQ(*front, *reference);

  // The watcher saw why the study stopped moving, that it resumed, and the end.
  ASSERT_TRUE(watch.Join().ok());
  const auto& events = watch.events();
  ASSERT_FALSE(events.empty());
  auto w = std::find_if(events.begin(), events.end(),
                        [](const v1::ProgressEvent& e) { return e.state() == v1::WAITING; });
  ASSERT_NE(w, events.end()) << "no WAITING event";
  EXPECT_THAT(w->message(), HasSubstr("no worker reachable"));
  EXPECT_TRUE(std::any_of(w, events.end(),
                          [](const v1::ProgressEvent& e) { return e.state() == v1::RUNNING; }));
  EXPECT_EQ(events.back().state(), v1::COMPLETED);
}

}  // namespace
}  // namespace sprung
