// A large generation through CommitGeneration. Informational throughput only: the test asserts
// that everything arrived, never how fast (machines differ).
#include <chrono>
#include <iostream>

#include "gtest/gtest.h"
#include "storage/postgres/postgres_study_store.h"
#include "storage/postgres/testing/local_postgres.h"
#include "storage/testing/study_store_contract.h"

namespace sprung::storage {
namespace {

TEST(PostgresThroughput, AGenerationOfFiftyThousandEvaluationsIsStoredInOneCommit) {
  constexpr int kEvaluations = 50000;
  absl::StatusOr<pgtest::LocalPostgres*> pg = pgtest::LocalPostgres::Shared();
  ASSERT_TRUE(pg.ok()) << pg.status();
  absl::StatusOr<std::string> db = (*pg)->CreateUniqueDatabase("throughput");
  ASSERT_TRUE(db.ok()) << db.status();
  auto store = PostgresStudyStore::Connect(*db, {});
  ASSERT_TRUE(store.ok()) << store.status();
  ASSERT_TRUE((*store)->CreateStudy(contract::MakeStudy("big")).ok());
  GenerationCommit commit = contract::MakeCommit("big", 0, 0, kEvaluations);
  for (EvaluationRecord& e : commit.evaluations) {
    e.params["spring_preload"] = 0.25 * static_cast<double>(e.eval_id);
    e.params["bump_gap"] = 0.031;
    e.metrics["peak_accel"] = 3.5;
  }

  const auto start = std::chrono::steady_clock::now();
  absl::Status committed = (*store)->CommitGeneration(commit);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(committed.ok()) << committed;
  const double rate = kEvaluations / seconds;
  std::cout << "CommitGeneration: " << kEvaluations << " evaluations in " << seconds
            << " s = " << static_cast<int64_t>(rate) << " evaluations/s\n";
  ::testing::Test::RecordProperty("evaluations_per_second", static_cast<int>(rate));

  EXPECT_EQ((*store)->GetStudy("big")->evaluations_done, kEvaluations);
  EvaluationFilter last;
  last.after_eval_id = kEvaluations - 2;
  absl::StatusOr<std::vector<EvaluationRecord>> tail = (*store)->ListEvaluations("big", last);
  ASSERT_TRUE(tail.ok()) << tail.status();
  ASSERT_EQ(tail->size(), 1u);
  EXPECT_EQ(tail->front().params.at("spring_preload"), 0.25 * (kEvaluations - 1));
}

}  // namespace
}  // namespace sprung::storage
