// PostgreSQL faults with real processes: the server restarted under a running study, away
// for longer than the store's own retries last, and away while the study's state changes.
// The test drives the outage from its main thread and asks the coordinator nothing while
// the database is down (GetStudy itself needs it); a WatchStudy stream, which the
// coordinator serves from memory, records what a user would have seen meanwhile.
#include <iostream>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/support/reliability/study_checks.h"
#include "tests/support/reliability/study_cluster.h"

namespace sprung {
namespace {

using ::testing::HasSubstr;
using testing::StudyCluster;

constexpr absl::Duration kStudyTimeout = absl::Minutes(2);

void ExpectWholeGenerations(const testing::StoredEvaluations& stored, int generations) {
  EXPECT_EQ(stored.rows, int64_t{generations} * 100);
  EXPECT_EQ(static_cast<int64_t>(stored.ids.size()), stored.rows) << "duplicated evaluations";
  EXPECT_EQ(static_cast<int>(stored.per_generation.size()), generations);
  for (const auto& [g, n] : stored.per_generation) EXPECT_EQ(n, 100) << "generation " << g;
}

bool Saw(const std::vector<v1::ProgressEvent>& events, v1::StudyState state,
         const std::string& text) {
  return std::any_of(events.begin(), events.end(), [&](const v1::ProgressEvent& e) {
    return e.state() == state && e.message().find(text) != std::string::npos;
  });
}

// Runs a study, takes PostgreSQL away for `outage` once generation 2 is stored, and checks
// that the study ends as an uninterrupted run does.
void RunThroughAnOutage(absl::Duration outage) {
  auto cluster = StudyCluster::Start({.coordinator_args = {"--store-retry-max", "1"}});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  auto spec = testing::QuarterCarStudy(8);
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto reference = testing::UninterruptedFront(c.client(), *spec, kStudyTimeout);
  ASSERT_TRUE(reference.ok()) << reference.status();

  auto study = c.client().Create(*spec);
  ASSERT_TRUE(study.ok()) << study.status();
  testing::WatchRecorder watch(c.coordinator()->address(), study->id(), kStudyTimeout);
  auto before = testing::WaitForGeneration(c.client(), study->id(), 2, kStudyTimeout);
  ASSERT_TRUE(before.ok()) << before.status();
  ASSERT_TRUE(c.postgres().Stop().ok());
  absl::SleepFor(outage);
  ASSERT_TRUE(c.postgres().Restart().ok()) << c.postgres().LogTail();
  const absl::Time back = absl::Now();
  auto moving = testing::WaitForGeneration(c.client(), study->id(), before->generation() + 2,
                                           kStudyTimeout);
  ASSERT_TRUE(moving.ok()) << moving.status();
  std::cout << "[ figures  ] after a " << absl::FormatDuration(outage)
            << " outage the study stored its next generations "
            << absl::FormatDuration(absl::Now() - back) << " after PostgreSQL was back\n";

  auto done = testing::WaitUntilFinished(c.client(), study->id(), kStudyTimeout);
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->state(), v1::COMPLETED) << done->message();
  EXPECT_EQ(done->evaluations_done(), 800);
  auto stored = testing::ReadStoredEvaluations(c.db(), study->id());
  ASSERT_TRUE(stored.ok()) << stored.status();
  ExpectWholeGenerations(*stored, 8);
  auto front = testing::FinalFront(c.client(), study->id());
  ASSERT_TRUE(front.ok()) << front.status();
  EXPECT_EQ(*front, *reference);

  ASSERT_TRUE(watch.Join().ok());
  if (outage > absl::Seconds(8)) {
    // Longer than the store's own retries: the runner's retry shows, and says why. (A
    // shorter outage is absorbed inside the store and the study simply stays RUNNING.)
    EXPECT_TRUE(Saw(watch.events(), v1::WAITING, "database unavailable"));
    EXPECT_TRUE(Saw(watch.events(), v1::RUNNING, "database reachable again"));
  }
  ASSERT_FALSE(watch.events().empty());
  EXPECT_EQ(watch.events().back().state(), v1::COMPLETED);
}

TEST(ReliabilityDatabase, APostgresRestartMidStudyLosesAndDoublesNothing) {
  RunThroughAnOutage(absl::Seconds(3));
}

TEST(ReliabilityDatabase, AnOutageLongerThanTheStoresOwnRetriesIsRiddenOutByTheRunner) {
  // The store gives up with UNAVAILABLE after about 7 s; the runner keeps trying.
  RunThroughAnOutage(absl::Seconds(10));
}

TEST(ReliabilityDatabase, AStateChangeMadeWhileTheDatabaseIsAwayIsStoredOnceItReturns) {
  auto cluster = StudyCluster::Start({.coordinator_args = {"--worker-backoff-max", "0.5",
                                                           "--store-retry-max", "1"}});
  ASSERT_TRUE(cluster.ok()) << cluster.status();
  StudyCluster& c = **cluster;
  auto spec = testing::QuarterCarStudy(12);
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto study = c.client().Create(*spec);
  ASSERT_TRUE(study.ok()) << study.status();
  ASSERT_TRUE(testing::WaitForGeneration(c.client(), study->id(), 1, kStudyTimeout).ok());
  // No workers: the study stores WAITING.
  ASSERT_TRUE(c.KillWorker(0).ok());
  ASSERT_TRUE(c.KillWorker(1).ok());
  auto waiting = testing::WaitForStudy(
      c.client(), study->id(), [](const v1::Study& s) { return s.state() == v1::WAITING; },
      absl::Seconds(30));
  ASSERT_TRUE(waiting.ok()) << waiting.status();
  // The workers return while PostgreSQL is away, so the switch back to RUNNING cannot be
  // stored when it happens (the store gives up after about 7 s; the outage lasts 10).
  ASSERT_TRUE(c.postgres().Stop().ok());
  ASSERT_TRUE(c.StartWorker(0).ok());
  ASSERT_TRUE(c.StartWorker(1).ok());
  absl::SleepFor(absl::Seconds(10));
  ASSERT_TRUE(c.postgres().Restart().ok()) << c.postgres().LogTail();

  // Once generations are stored again, the stored state must say so too.
  auto moving = testing::WaitForGeneration(c.client(), study->id(), waiting->generation() + 1,
                                           kStudyTimeout);
  ASSERT_TRUE(moving.ok()) << moving.status();
  if (moving->state() != v1::COMPLETED) {
    EXPECT_EQ(moving->state(), v1::RUNNING) << moving->message();
  }
  auto done = testing::WaitUntilFinished(c.client(), study->id(), kStudyTimeout);
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->state(), v1::COMPLETED) << done->message();
  auto stored = testing::ReadStoredEvaluations(c.db(), study->id());
  ASSERT_TRUE(stored.ok()) << stored.status();
  ExpectWholeGenerations(*stored, 12);
}

}  // namespace
}  // namespace sprung
