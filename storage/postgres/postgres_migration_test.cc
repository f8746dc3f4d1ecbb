// Migrations that move stored data, against a real PostgreSQL: a database left by an older
// release is built with the old migrations only, then Connect() applies the rest.
//
// ApplyMigrations always applies every embedded migration, so the old schema is made by hand:
// 001's embedded SQL and its schema_migrations row, exactly what ApplyMigrations would have
// done at that release.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "storage/postgres/migrations.h"
#include "storage/postgres/pg_connection.h"
#include "storage/postgres/postgres_study_store.h"
#include "storage/postgres/queries.h"
#include "storage/postgres/testing/local_postgres.h"

namespace sprung::storage {
namespace {

using pg::Param;
using pg::PgConnection;
using pgtest::LocalPostgres;

// The schema as 001 left it, with what an identification study and a search study stored
// then: the identification study's step in `island` and a label checkpoint per batch.
constexpr char kRowsBefore002[] = R"sql(
INSERT INTO studies (id, name, owner, spec, spec_json, status, evaluations_done,
                     evaluations_total, last_generation)
VALUES
  ('ident', 'bump stop', 'alice', '\x0a01', '{"name": "bump stop", "algorithm":
     {"identification": {"parameters": [{"name": "ks"}]}}}', 'running', 4, 100, 1),
  ('search', 'ga', 'alice', '\x0a02', '{"name": "ga", "algorithm":
     {"nsga2": {"population_size": 4}}, "objectives": [{"name": "rms"}]}', 'completed', 4, 4, 1);
INSERT INTO evaluations (study_id, eval_id, generation, island, params, objectives, constraints,
                         metrics, status)
VALUES
  ('ident', 0, 0, 0, '{"ks": 20000}', '{0.5}', '{}', '{"fit_error": 0.5}', 'ok'),
  ('ident', 1, 0, 0, '{"ks": 21000}', '{0.4}', '{}', '{"fit_error": 0.4}', 'ok'),
  ('ident', 2, 1, 1, '{"ks": 21500}', '{0.3}', '{}', '{"fit_error": 0.3}', 'ok'),
  ('ident', 3, 1, 2, '{"ks": 21800}', '{0.2}', '{}', '{"fit_error": 0.2}', 'failed'),
  ('search', 0, 0, 0, '{"k": 1}', '{1, 2}', '{}', '{}', 'ok'),
  ('search', 1, 0, 1, '{"k": 2}', '{2, 1}', '{}', '{}', 'ok'),
  ('search', 2, 1, 2, '{"k": 3}', '{3, 0}', '{}', '{}', 'ok'),
  ('search', 3, 1, 1, '{"k": 4}', '{0, 3}', '{}', '{}', 'ok');
INSERT INTO checkpoints (study_id, generation, state)
VALUES
  ('ident', 0, convert_to('identification step 0: nominal', 'UTF8')),
  ('ident', 1, convert_to('identification step 1: fit', 'UTF8')),
  ('search', 0, '\x00ff01'),
  ('search', 1, '\x00ff02');
)sql";

class Migration002Test : public ::testing::Test {
 protected:
  void SetUp() override {
    absl::StatusOr<LocalPostgres*> server = LocalPostgres::Shared();
    ASSERT_TRUE(server.ok()) << server.status();
    absl::StatusOr<std::string> db = (*server)->CreateUniqueDatabase("migrate");
    ASSERT_TRUE(db.ok()) << db.status();
    conninfo_ = *db;
    auto conn = PgConnection::Connect(conninfo_, std::chrono::seconds(5));
    ASSERT_TRUE(conn.ok()) << conn.status();
    conn_ = std::move(*conn);
  }

  // The database as the release with only migration 001 left it.
  void MigrateTo001() {
    absl::StatusOr<std::vector<pg::Migration>> known = pg::EmbeddedMigrations();
    ASSERT_TRUE(known.ok()) << known.status();
    ASSERT_GE(known->size(), 2u);
    const pg::Migration& first = known->front();
    ASSERT_EQ(first.name, "001_initial_schema.sql");
    ASSERT_TRUE(conn_->Exec(pg::kCreateMigrationsTable).ok());
    ASSERT_TRUE(conn_->ExecScript(first.name.c_str(), first.sql).ok());
    ASSERT_TRUE(
        conn_->Exec(pg::kRecordMigration, {Param::Int(first.version), Param::Text(first.name)})
            .ok());
  }

  std::string conninfo_;
  std::unique_ptr<PgConnection> conn_;
};

TEST_F(Migration002Test, MovesAnIdentificationStudysStepOutOfIslandAndDropsItsLabels) {
  MigrateTo001();
  ASSERT_TRUE(conn_->ExecScript("rows before 002", kRowsBefore002).ok());

  auto store = PostgresStudyStore::Connect(conninfo_, {});  // applies 002 and any later ones
  ASSERT_TRUE(store.ok()) << store.status();
  EXPECT_EQ((*store)->schema_version(), pg::EmbeddedMigrations()->back().version);

  absl::StatusOr<std::vector<EvaluationRecord>> ident = (*store)->ListEvaluations("ident", {});
  ASSERT_TRUE(ident.ok()) << ident.status();
  ASSERT_EQ(ident->size(), 4u);
  const int want_steps[] = {0, 0, 1, 2};
  for (size_t i = 0; i < ident->size(); ++i) {
    const EvaluationRecord& e = (*ident)[i];
    EXPECT_EQ(e.step, std::optional<int>(want_steps[i])) << e.eval_id;
    EXPECT_EQ(e.island, 0) << e.eval_id;
    EXPECT_EQ(e.generation, i < 2 ? 0 : 1) << e.eval_id;
  }
  EXPECT_EQ((*ident)[3].status, "failed");
  EXPECT_EQ((*ident)[3].params.at("ks"), 21800.0);
  absl::StatusOr<std::optional<CheckpointRecord>> ident_checkpoint =
      (*store)->LatestCheckpoint("ident");
  ASSERT_TRUE(ident_checkpoint.ok()) << ident_checkpoint.status();
  EXPECT_FALSE(ident_checkpoint->has_value());
  // The study itself is as it was.
  absl::StatusOr<StudyRecord> study = (*store)->GetStudy("ident");
  ASSERT_TRUE(study.ok()) << study.status();
  EXPECT_EQ(study->generation, 1);
  EXPECT_EQ(study->evaluations_done, 4);

  absl::StatusOr<std::vector<EvaluationRecord>> search = (*store)->ListEvaluations("search", {});
  ASSERT_TRUE(search.ok()) << search.status();
  ASSERT_EQ(search->size(), 4u);
  const int want_islands[] = {0, 1, 2, 1};
  for (size_t i = 0; i < search->size(); ++i) {
    EXPECT_EQ((*search)[i].island, want_islands[i]) << i;
    EXPECT_EQ((*search)[i].step, std::nullopt) << i;
  }
  EXPECT_EQ((*search)[2].objectives, (std::vector<double>{3.0, 0.0}));
  absl::StatusOr<std::optional<CheckpointRecord>> search_checkpoint =
      (*store)->LatestCheckpoint("search");
  ASSERT_TRUE(search_checkpoint.ok() && search_checkpoint->has_value());
  EXPECT_EQ((*search_checkpoint)->generation, 1);
  EXPECT_EQ((*search_checkpoint)->state, std::string("\x00\xff\x02", 3));
  absl::StatusOr<pg::PgResult> checkpoints =
      conn_->Exec({"count_checkpoints", "SELECT count(*) FROM checkpoints"});
  ASSERT_TRUE(checkpoints.ok()) << checkpoints.status();
  EXPECT_EQ(checkpoints->Int(0, 0), 2);  // the search study's two
}

TEST_F(Migration002Test, RunningItAgainChangesNothing) {
  MigrateTo001();
  ASSERT_TRUE(conn_->ExecScript("rows before 002", kRowsBefore002).ok());
  ASSERT_TRUE(PostgresStudyStore::Connect(conninfo_, {}).ok());
  // Rows written after the migration carry their step already; a second run must neither move
  // them again nor touch another study.
  auto store = PostgresStudyStore::Connect(conninfo_, {});
  ASSERT_TRUE(store.ok()) << store.status();
  GenerationCommit later;
  later.study_id = "ident";
  later.generation = 2;
  EvaluationRecord e;
  e.eval_id = 4;
  e.generation = 2;
  e.step = 3;
  e.island = 0;
  e.objectives = {0.1};
  e.status = "ok";
  later.evaluations = {e};
  ASSERT_TRUE((*store)->CommitGeneration(later).ok());

  const pg::Migration m002 = pg::EmbeddedMigrations()->at(1);
  ASSERT_EQ(m002.version, 2);
  ASSERT_TRUE(conn_->ExecScript(m002.name.c_str(), m002.sql).ok());
  absl::StatusOr<std::vector<EvaluationRecord>> ident = (*store)->ListEvaluations("ident", {});
  ASSERT_TRUE(ident.ok()) << ident.status();
  ASSERT_EQ(ident->size(), 5u);
  const int want_steps[] = {0, 0, 1, 2, 3};
  for (size_t i = 0; i < ident->size(); ++i) {
    EXPECT_EQ((*ident)[i].step, std::optional<int>(want_steps[i])) << i;
    EXPECT_EQ((*ident)[i].island, 0) << i;
  }
  absl::StatusOr<std::vector<EvaluationRecord>> search = (*store)->ListEvaluations("search", {});
  ASSERT_TRUE(search.ok()) << search.status();
  EXPECT_EQ((*search)[2].island, 2);
  EXPECT_EQ((*search)[2].step, std::nullopt);
  EXPECT_TRUE((*store)->LatestCheckpoint("search")->has_value());
}

TEST_F(Migration002Test, AppliesToAnEmptyDatabaseAndAddsANullableStep) {
  auto store = PostgresStudyStore::Connect(conninfo_, {});
  ASSERT_TRUE(store.ok()) << store.status();
  absl::StatusOr<pg::PgResult> column =
      conn_->Exec({"step_column",
                   "SELECT data_type || ' ' || is_nullable FROM information_schema.columns"
                   " WHERE table_name = 'evaluations' AND column_name = 'step'"});
  ASSERT_TRUE(column.ok()) << column.status();
  ASSERT_EQ(column->rows(), 1);
  EXPECT_EQ(column->Text(0, 0), "integer YES");
}

// 003 adds the forecast columns: rows stored before it read without a prediction, and the
// same database then keeps one for a new row.
TEST_F(Migration002Test, Migration003LeavesOldRowsWithoutAPredictionAndStoresNewOnes) {
  MigrateTo001();
  ASSERT_TRUE(conn_->ExecScript("rows before 002", kRowsBefore002).ok());
  auto store = PostgresStudyStore::Connect(conninfo_, {});
  ASSERT_TRUE(store.ok()) << store.status();
  auto before = (*store)->ListEvaluations("search", {});
  ASSERT_TRUE(before.ok()) << before.status();
  ASSERT_EQ(before->size(), 4u);
  for (const EvaluationRecord& e : *before) EXPECT_FALSE(e.prediction.has_value()) << e.eval_id;

  GenerationCommit commit;
  commit.study_id = "search";
  commit.generation = 2;
  EvaluationRecord e;
  e.eval_id = 4;
  e.generation = 2;
  e.objectives = {1.5, 1.5};
  e.status = "ok";
  e.prediction = PredictionRecord{{1.25, 1.75}, {0.5, 0.25}};
  commit.evaluations.push_back(e);
  ASSERT_TRUE((*store)->CommitGeneration(commit).ok());
  auto after = (*store)->ListEvaluations("search", {});
  ASSERT_TRUE(after.ok()) << after.status();
  ASSERT_EQ(after->size(), 5u);
  ASSERT_TRUE(after->back().prediction.has_value());
  EXPECT_EQ(after->back().prediction->mean, (std::vector<double>{1.25, 1.75}));
  EXPECT_EQ(after->back().prediction->sd, (std::vector<double>{0.5, 0.25}));

  absl::StatusOr<pg::PgResult> columns = conn_->Exec(
      {"prediction_columns",
       "SELECT column_name || ' ' || data_type || ' ' || is_nullable FROM"
       " information_schema.columns WHERE table_name = 'evaluations' AND column_name LIKE"
       " 'predicted_%' ORDER BY column_name"});
  ASSERT_TRUE(columns.ok()) << columns.status();
  ASSERT_EQ(columns->rows(), 2);
  EXPECT_EQ(columns->Text(0, 0), "predicted_mean ARRAY YES");
  EXPECT_EQ(columns->Text(1, 0), "predicted_sd ARRAY YES");
}

}  // namespace
}  // namespace sprung::storage
