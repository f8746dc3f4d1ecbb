// PostgresStudyStore riding out PostgreSQL restarts and outages. Each test owns its server,
// because restarting the shared one would disturb the other tests.
#include <atomic>

#include "gtest/gtest.h"
#include "storage/postgres/postgres_study_store.h"
#include "storage/postgres/testing/local_postgres.h"
#include "storage/testing/study_store_contract.h"

namespace sprung::storage {
namespace {

using contract::MakeCommit;
using contract::MakeStudy;
using pgtest::LocalPostgres;

class PostgresReconnectTest : public ::testing::Test {
 protected:
  void SetUp() override {
    absl::StatusOr<std::unique_ptr<LocalPostgres>> pg = LocalPostgres::Start();
    ASSERT_TRUE(pg.ok()) << pg.status();
    pg_ = std::move(*pg);
  }

  std::unique_ptr<PostgresStudyStore> Connect(const PostgresStudyStore::Options& options) {
    auto store = PostgresStudyStore::Connect(pg_->ConnectionString(), options);
    EXPECT_TRUE(store.ok()) << store.status();
    return store.ok() ? std::move(*store) : nullptr;
  }

  std::unique_ptr<LocalPostgres> pg_;
};

TEST_F(PostgresReconnectTest, StoreKeepsWorkingAfterTheServerRestarts) {
  PostgresStudyStore::Options options;
  options.pool_size = 3;
  std::unique_ptr<PostgresStudyStore> store = Connect(options);
  ASSERT_NE(store, nullptr);
  ASSERT_TRUE(store->CreateStudy(MakeStudy("s1")).ok());
  ASSERT_TRUE(store->CommitGeneration(MakeCommit("s1", 0, 0, 20)).ok());
  ASSERT_TRUE(pg_->Restart().ok()) << pg_->LogTail();
  // Every pooled connection is dead now; the calls must reconnect on their own.
  absl::Status committed = store->CommitGeneration(MakeCommit("s1", 1, 20, 20));
  ASSERT_TRUE(committed.ok()) << committed;
  absl::StatusOr<StudyRecord> study = store->GetStudy("s1");
  ASSERT_TRUE(study.ok()) << study.status();
  EXPECT_EQ(study->evaluations_done, 40);
  EXPECT_EQ(study->generation, 1);
}

TEST_F(PostgresReconnectTest, ACommitCutOffByARestartIsRetriedAndStoredOnce) {
  std::atomic<int> calls{0};
  PostgresStudyStore::Options options;
  options.commit_hook = [&](std::string_view step) -> absl::Status {
    // The first attempt loses its connection after the evaluations went in, before COMMIT.
    if (step == "evaluations" && calls.fetch_add(1) == 0) return pg_->Restart();
    return absl::OkStatus();
  };
  std::unique_ptr<PostgresStudyStore> store = Connect(options);
  ASSERT_NE(store, nullptr);
  ASSERT_TRUE(store->CreateStudy(MakeStudy("s1")).ok());
  absl::Status committed = store->CommitGeneration(MakeCommit("s1", 0, 1, 500));
  ASSERT_TRUE(committed.ok()) << committed << "\n" << pg_->LogTail();
  EXPECT_GE(calls.load(), 2);  // the transaction really ran twice
  absl::StatusOr<std::vector<EvaluationRecord>> stored = store->ListEvaluations("s1", {});
  ASSERT_TRUE(stored.ok()) << stored.status();
  EXPECT_EQ(stored->size(), 500u);
  EXPECT_EQ(store->GetStudy("s1")->evaluations_done, 500);
  EXPECT_TRUE(store->LatestCheckpoint("s1")->has_value());
}

TEST_F(PostgresReconnectTest, CallsFailWithUnavailableWhileTheServerStaysDownAndRecoverAfter) {
  PostgresStudyStore::Options options;
  options.max_attempts = 3;
  options.initial_backoff = std::chrono::milliseconds(10);
  options.max_backoff = std::chrono::milliseconds(20);
  options.connect_timeout = std::chrono::seconds(2);
  std::unique_ptr<PostgresStudyStore> store = Connect(options);
  ASSERT_NE(store, nullptr);
  ASSERT_TRUE(store->CreateStudy(MakeStudy("s1")).ok());
  pg_->Kill();
  EXPECT_EQ(store->GetStudy("s1").status().code(), absl::StatusCode::kUnavailable);
  EXPECT_EQ(store->CommitGeneration(MakeCommit("s1", 0, 1, 5)).code(),
            absl::StatusCode::kUnavailable);
  ASSERT_TRUE(pg_->Restart().ok()) << pg_->LogTail();  // crash recovery
  absl::StatusOr<StudyRecord> study = store->GetStudy("s1");
  ASSERT_TRUE(study.ok()) << study.status();
  EXPECT_EQ(study->evaluations_done, 0);
  EXPECT_TRUE(store->CommitGeneration(MakeCommit("s1", 0, 1, 5)).ok());
}

TEST_F(PostgresReconnectTest, ConnectGivesUpWithUnavailableWhenNoServerListens) {
  pg_->Kill();
  PostgresStudyStore::Options options;
  options.max_attempts = 2;
  options.initial_backoff = std::chrono::milliseconds(10);
  auto store = PostgresStudyStore::Connect(pg_->ConnectionString(), options);
  EXPECT_EQ(store.status().code(), absl::StatusCode::kUnavailable) << store.status();
}

}  // namespace
}  // namespace sprung::storage
