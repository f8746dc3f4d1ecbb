// PostgresStudyStore against a real PostgreSQL (LocalPostgres): the shared StudyStore contract
// plus what only PostgreSQL has: migrations, transactions failing midway, reconnects.
#include "storage/postgres/postgres_study_store.h"

#include <libpq-fe.h>

#include <thread>

#include "gtest/gtest.h"
#include "storage/postgres/migrations.h"
#include "storage/postgres/pg_connection.h"
#include "storage/postgres/queries.h"
#include "storage/postgres/testing/local_postgres.h"
#include "storage/testing/study_store_contract.h"

namespace sprung::storage {
namespace {

using contract::MakeCommit;
using contract::MakeStudy;
using contract::StoreFactory;
using contract::StudyStoreContract;
using pgtest::LocalPostgres;

// A fresh database on the server shared by this process.
absl::StatusOr<std::string> FreshDatabase() {
  absl::StatusOr<LocalPostgres*> pg = LocalPostgres::Shared();
  if (!pg.ok()) return pg.status();
  return (*pg)->CreateUniqueDatabase("store");
}

INSTANTIATE_TEST_SUITE_P(Postgres, StudyStoreContract,
                         ::testing::Values(StoreFactory{
                             "Postgres",
                             []() -> absl::StatusOr<std::unique_ptr<StudyStore>> {
                               absl::StatusOr<std::string> db = FreshDatabase();
                               if (!db.ok()) return db.status();
                               auto store = PostgresStudyStore::Connect(*db, {});
                               if (!store.ok()) return store.status();
                               return std::unique_ptr<StudyStore>(std::move(*store));
                             }}),
                         contract::StoreFactoryName);

// One SQL answer through plain libpq, bypassing the store: "" on error.
std::string QueryValue(const std::string& conninfo, const char* sql) {
  PGconn* conn = PQconnectdb(conninfo.c_str());
  std::string value;
  PGresult* result = PQexec(conn, sql);
  if (PQresultStatus(result) == PGRES_TUPLES_OK && PQntuples(result) > 0) {
    value = PQgetvalue(result, 0, 0);
  } else if (PQresultStatus(result) == PGRES_COMMAND_OK) {
    value = "ok";
  }
  PQclear(result);
  PQfinish(conn);
  return value;
}

class PostgresStudyStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    absl::StatusOr<std::string> db = FreshDatabase();
    ASSERT_TRUE(db.ok()) << db.status();
    conninfo_ = *db;
  }
  std::string conninfo_;
};

TEST_F(PostgresStudyStoreTest, MigrationsApplyOnAnEmptyDatabaseAndAreANoOpTheSecondTime) {
  auto first = PostgresStudyStore::Connect(conninfo_, {});
  ASSERT_TRUE(first.ok()) << first.status();
  absl::StatusOr<std::vector<pg::Migration>> known = pg::EmbeddedMigrations();
  ASSERT_TRUE(known.ok()) << known.status();
  EXPECT_EQ((*first)->schema_version(), known->back().version);
  const std::string count = std::to_string(known->size());
  const char* kSummary = "SELECT count(*) || ' ' || max(applied_at)::text FROM schema_migrations";
  const std::string applied = QueryValue(conninfo_, kSummary);
  EXPECT_EQ(applied.substr(0, count.size() + 1), count + " ");
  auto second = PostgresStudyStore::Connect(conninfo_, {});
  ASSERT_TRUE(second.ok()) << second.status();
  EXPECT_EQ(QueryValue(conninfo_, kSummary), applied);  // same rows, same times
  EXPECT_EQ(QueryValue(conninfo_, "SELECT to_regclass('evaluations') IS NOT NULL"), "t");
}

TEST_F(PostgresStudyStoreTest, SeveralProcessesStartingAtOnceMigrateTheDatabaseOnce) {
  constexpr int kStarters = 4;
  std::vector<absl::Status> results(kStarters);
  std::vector<std::thread> threads;
  for (int i = 0; i < kStarters; ++i) {
    threads.emplace_back(
        [&, i] { results[i] = PostgresStudyStore::Connect(conninfo_, {}).status(); });
  }
  for (std::thread& t : threads) t.join();
  for (const absl::Status& s : results) EXPECT_TRUE(s.ok()) << s;
  EXPECT_EQ(QueryValue(conninfo_, "SELECT count(*) FROM schema_migrations"),
            std::to_string(pg::EmbeddedMigrations()->size()));
}

TEST_F(PostgresStudyStoreTest, ADatabaseMigratedByANewerReleaseIsRefused) {
  ASSERT_TRUE(PostgresStudyStore::Connect(conninfo_, {}).ok());
  ASSERT_EQ(QueryValue(conninfo_,
                       "INSERT INTO schema_migrations (version, name) VALUES (999, '999_x.sql')"),
            "ok");
  EXPECT_EQ(PostgresStudyStore::Connect(conninfo_, {}).status().code(),
            absl::StatusCode::kFailedPrecondition);
}

TEST_F(PostgresStudyStoreTest, WithoutApplyMigrationsAnUnmigratedDatabaseIsRefused) {
  PostgresStudyStore::Options options;
  options.apply_migrations = false;
  EXPECT_EQ(PostgresStudyStore::Connect(conninfo_, options).status().code(),
            absl::StatusCode::kFailedPrecondition);
  ASSERT_TRUE(PostgresStudyStore::Connect(conninfo_, {}).ok());
  EXPECT_TRUE(PostgresStudyStore::Connect(conninfo_, options).ok());
}

TEST_F(PostgresStudyStoreTest, ConnectAcceptsAUrlAsWellAsAConnectionString) {
  absl::StatusOr<LocalPostgres*> pg = LocalPostgres::Shared();
  ASSERT_TRUE(pg.ok()) << pg.status();
  const std::string db = conninfo_.substr(conninfo_.find("dbname=") + 7);
  auto store = PostgresStudyStore::Connect((*pg)->Url(db.substr(0, db.find(' '))), {});
  ASSERT_TRUE(store.ok()) << store.status();
  EXPECT_TRUE((*store)->CreateStudy(MakeStudy("via-url")).ok());
}

TEST(PostgresStudyStoreOptions, ValidateNamesTheOffendingField) {
  PostgresStudyStore::Options options;
  EXPECT_TRUE(options.Validate().ok());
  options.pool_size = 0;
  EXPECT_NE(options.Validate().message().find("pool_size"), std::string::npos);
  options = {};
  options.max_backoff = std::chrono::milliseconds(1);
  EXPECT_NE(options.Validate().message().find("max_backoff"), std::string::npos);
  options = {};
  options.max_attempts = 0;
  EXPECT_EQ(PostgresStudyStore::Connect("host=127.0.0.1", options).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST_F(PostgresStudyStoreTest, ACommitThatFailsAfterItsEvaluationsStoresNothing) {
  PostgresStudyStore::Options options;
  options.commit_hook = [](std::string_view step) {
    return step == "checkpoint" ? absl::InternalError("injected after the checkpoint")
                                : absl::OkStatus();
  };
  auto store = PostgresStudyStore::Connect(conninfo_, options);
  ASSERT_TRUE(store.ok()) << store.status();
  ASSERT_TRUE((*store)->CreateStudy(MakeStudy("s1")).ok());
  GenerationCommit commit = MakeCommit("s1", 0, 1, 100);
  commit.state = GenerationCommit::StateChange{StudyState::kRunning, "running"};
  EXPECT_EQ((*store)->CommitGeneration(commit).code(), absl::StatusCode::kInternal);
  EXPECT_EQ((*store)->GetStudy("s1")->state, StudyState::kPending);
  EXPECT_TRUE((*store)->ListEvaluations("s1", {})->empty());
  EXPECT_FALSE((*store)->GetFront("s1", std::nullopt)->has_value());
  EXPECT_FALSE((*store)->LatestCheckpoint("s1")->has_value());
  EXPECT_EQ((*store)->GetStudy("s1")->evaluations_done, 0);
  EXPECT_EQ((*store)->GetStudy("s1")->generation, -1);
}

TEST_F(PostgresStudyStoreTest, ADatabaseErrorInTheLastBatchRollsBackTheEarlierBatches) {
  PostgresStudyStore::Options options;
  options.insert_batch_rows = 10;
  auto store = PostgresStudyStore::Connect(conninfo_, options);
  ASSERT_TRUE(store.ok()) << store.status();
  ASSERT_TRUE((*store)->CreateStudy(MakeStudy("s1")).ok());
  GenerationCommit commit = MakeCommit("s1", 0, 1, 35);
  commit.evaluations.back().error = "not UTF-8: \xff\xfe";  // refused by the server
  EXPECT_EQ((*store)->CommitGeneration(commit).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE((*store)->ListEvaluations("s1", {})->empty());
  EXPECT_EQ((*store)->GetStudy("s1")->evaluations_done, 0);
}

}  // namespace
}  // namespace sprung::storage

namespace sprung::storage {
namespace {

// A holder paused inside a fenced commit keeps its study's lease row locked (FOR SHARE). A
// replica taking the study over is told at once that the study is being committed, instead
// of waiting on the row while its own leases go unrenewed, and the server ends the paused
// transaction once it has been idle 5 s, so the takeover then goes through.
TEST_F(PostgresStudyStoreTest, APausedCommitBlocksATakeoverNoLongerThanTheIdleTransactionTimeout) {
  auto store = PostgresStudyStore::Connect(conninfo_, {});
  ASSERT_TRUE(store.ok()) << store.status();
  ASSERT_TRUE((*store)->CreateStudy(MakeStudy("s1")).ok());
  ASSERT_TRUE((*store)->AcquireLease("s1", "replica-a", std::chrono::milliseconds(100)).ok());
  // The paused holder: a session set up as the store's are, stopped after the lease check of
  // its commit.
  auto paused = pg::PgConnection::Connect(conninfo_, std::chrono::seconds(5));
  ASSERT_TRUE(paused.ok()) << paused.status();
  ASSERT_TRUE((*paused)->ExecScript("begin", "BEGIN").ok());
  ASSERT_TRUE((*paused)->Exec(pg::kLeaseForCommit, {pg::Param::Text("s1")}).ok());
  const auto since = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a's lease has expired

  // Refused rather than granted: had it waited for the row, it would have got the lease once
  // the server ended the paused transaction.
  absl::StatusOr<Lease> refused = (*store)->AcquireLease("s1", "replica-b", std::chrono::hours(1));
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(refused.status().message().find("being committed by its holder"), std::string::npos)
      << refused.status();

  absl::StatusOr<Lease> taken = refused;
  while (!taken.ok() && std::chrono::steady_clock::now() - since < std::chrono::seconds(20)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    taken = (*store)->AcquireLease("s1", "replica-b", std::chrono::hours(1));
  }
  ASSERT_TRUE(taken.ok()) << taken.status();
  EXPECT_EQ(taken->epoch, 2);
  // The woken holder finds its session ended: its commit is retried on a new connection,
  // where the fence refuses it.
  EXPECT_EQ((*paused)->ExecScript("go on", "SELECT 1").code(), absl::StatusCode::kUnavailable);
}

}  // namespace
}  // namespace sprung::storage
