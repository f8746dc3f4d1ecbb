// Section "Storage": evaluations persisted per second by PostgresStudyStore::CommitGeneration
// into a real local PostgreSQL, and the same number of trials stored by Optuna's RDB storage
// (bench/optuna_trials.py: /usr/bin/python3, SQLAlchemy and psycopg2) on the same server in
// the same run.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "bench/bench_util.h"
#include "bench/sections.h"
#include "nlohmann/json.hpp"
#include "storage/postgres/postgres_study_store.h"
#include "storage/postgres/testing/local_postgres.h"

namespace sprung::bench {
namespace {

constexpr int kParams = 10;
constexpr int kMetrics = 4;

storage::StudyRecord Study(const std::string& id, int64_t total) {
  storage::StudyRecord s;
  s.id = id;
  s.name = id;
  s.owner = "bench";
  s.spec = "bench";
  s.spec_json = R"({"algorithm": "nsga2"})";
  s.evaluations_total = total;
  return s;
}

// One generation as the study runner commits it: every evaluation with its parameters,
// objectives and metrics, the front and the checkpoint.
storage::GenerationCommit Generation(const std::string& study, int generation, int64_t first,
                                     int count) {
  storage::GenerationCommit commit;
  commit.study_id = study;
  commit.generation = generation;
  for (int i = 0; i < count; ++i) {
    storage::EvaluationRecord e;
    e.eval_id = first + i;
    e.generation = generation;
    for (int p = 0; p < kParams; ++p) {
      e.params[absl::StrCat("p", p)] = static_cast<double>((e.eval_id * 7 + p) % 1000) / 1000.0;
    }
    e.objectives = {0.001 * static_cast<double>(e.eval_id), 1.0 - 0.001 * e.eval_id};
    for (int m = 0; m < kMetrics; ++m) e.metrics[absl::StrCat("m", m)] = 0.5 * e.eval_id + m;
    e.status = "ok";
    e.worker = "127.0.0.1:7070";
    e.sim_ms = 3.5;
    commit.evaluations.push_back(std::move(e));
  }
  commit.front = storage::FrontRecord{generation, {first, first + 1}, 0.5};
  commit.checkpoint = storage::CheckpointRecord{generation, std::string(4096, 'c')};
  return commit;
}

// Evaluations per second storing `total` evaluations in generations of `per_generation`;
// *client_share: the fraction of the wall time this thread spent on the CPU (encoding rows,
// libpq), the rest being the server and the socket.
double SprungRate(storage::StudyStore& store, const std::string& id, int total,
                  int per_generation, double* client_share = nullptr) {
  if (!store.CreateStudy(Study(id, total)).ok()) return NAN;
  std::vector<storage::GenerationCommit> commits;
  for (int g = 0; g * per_generation < total; ++g) {
    commits.push_back(Generation(id, g, static_cast<int64_t>(g) * per_generation,
                                 std::min(per_generation, total - g * per_generation)));
  }
  bool ok = true;
  double cpu = 0.0;
  const double t = TimeSeconds([&] {
    cpu = CpuSeconds([&] {
      for (const auto& c : commits) ok = ok && store.CommitGeneration(c).ok();
    });
  });
  if (client_share != nullptr) *client_share = cpu / t;
  return ok ? total / t : NAN;
}

absl::StatusOr<nlohmann::json> RunOptuna(const std::string& url, int trials) {
  const std::string script = std::string(SPRUNG_BENCH_SOURCE_DIR) + "/optuna_trials.py";
  const std::string command = absl::StrCat("/usr/bin/python3 ", script, " '", url, "' ", trials,
                                           " ", kParams, " ", kMetrics);
  return RunJsonCommand(command);
}

}  // namespace

void RunStorageSection(const SuiteOptions& options) {
  std::cout << "### Storage: PostgreSQL, Sprung against Optuna's RDB storage\n\n";
  auto pg = pgtest::LocalPostgres::Shared();
  if (!pg.ok()) {
    std::cout << "Skipped: no local PostgreSQL (" << pg.status() << ").\n\n";
    return;
  }
  auto db = (*pg)->CreateUniqueDatabase("bench");
  if (!db.ok()) {
    std::cout << "Skipped: " << db.status() << "\n\n";
    return;
  }
  auto store = storage::PostgresStudyStore::Connect(*db, {});
  if (!store.ok()) {
    std::cout << "Skipped: " << store.status() << "\n\n";
    return;
  }
  const int runs = options.quick ? 1 : 5;
  const int big = options.quick ? 5000 : 20000;
  const int optuna_trials = options.quick ? 100 : 150;
  std::vector<double> large, per100, small_same, client;
  for (int r = 0; r < runs; ++r) {
    Progress(absl::StrCat("storage: run ", r + 1, " of ", runs));
    double share = 0.0;
    large.push_back(SprungRate(**store, absl::StrCat("big", r), big, big, &share));
    client.push_back(share);
    per100.push_back(SprungRate(**store, absl::StrCat("g100_", r), big, 100));
    small_same.push_back(SprungRate(**store, absl::StrCat("same", r), optuna_trials, 100));
  }
  // Optuna on the same server, a fresh database per run (study names are unique per storage).
  std::vector<double> ask_tell, add_trials;
  std::string version;
  std::string error;
  for (int r = 0; r < (options.quick ? 1 : 3); ++r) {
    Progress(absl::StrCat("storage: optuna run ", r + 1));
    const std::string name = absl::StrCat("optuna_bench_", getpid(), "_", r);
    if (absl::StatusOr<std::string> created = (*pg)->CreateDatabase(name); !created.ok()) {
      error = std::string(created.status().message());
      continue;
    }
    // SQLAlchemy names the driver in the scheme.
    const std::string url = (*pg)->Url(name);
    auto result = RunOptuna("postgresql+psycopg2" + url.substr(url.find("://")), optuna_trials);
    if (!result.ok()) {
      error = std::string(result.status().message());
      continue;
    }
    ask_tell.push_back((*result)["ask_tell"].get<double>());
    add_trials.push_back((*result)["add_trials"].get<double>());
    version = (*result)["optuna"].get<std::string>();
  }
  PrintTable(
      {"what", "evaluations (trials) / s, median"},
      {{absl::StrFormat("Sprung: %d evaluations in one generation (one commit)", big),
        Fixed(Median(large), 0)},
       {absl::StrFormat("Sprung: %d evaluations in generations of 100", big),
        Fixed(Median(per100), 0)},
       {absl::StrFormat("Sprung: %d evaluations in generations of 100", optuna_trials),
        Fixed(Median(small_same), 0)},
       {absl::StrFormat("Optuna %s RDB: %d trials, ask/tell one by one", version, optuna_trials),
        ask_tell.empty() ? "not run" : Fixed(Median(ask_tell), 1)},
       {absl::StrFormat("Optuna %s RDB: %d trials, one add_trials call", version, optuna_trials),
        add_trials.empty() ? "not run" : Fixed(Median(add_trials), 1)}});
  std::cout << absl::StrFormat(
      "Every evaluation (trial) carries %d float parameters, 2 objectives and %d metrics (Optuna: "
      "user attributes); Sprung's commits also write the front and a 4 KiB checkpoint. Runs: "
      "%d (Sprung), %d (Optuna), medians. The server is storage/postgres/testing/local_postgres "
      "(fsync=off for both; commits stay synchronous to the server). In the one-commit case "
      "the committing thread was on the CPU for %.0f %% of the wall time (encoding the rows as "
      "text arrays, libpq); the rest is the server parsing them (jsonb, float8[]), inserting "
      "and indexing, on the same two cores.\n\n",
      kParams, kMetrics, runs, options.quick ? 1 : 3, 100.0 * Median(client));
  if (!error.empty()) std::cout << "Optuna run failed: " << error << "\n\n";
  RecordTarget("PostgreSQL persistence, generations of 100 (evaluations/s)", ">= 20000",
               Median(per100), 20000, true, 0);
  RecordTarget("PostgreSQL persistence, one large generation (evaluations/s)", ">= 20000",
               Median(large), 20000, true, 0);
  if (!ask_tell.empty()) {
    RecordTarget("Sprung / Optuna ask-tell trial throughput", ">= 100",
                 Median(small_same) / Median(ask_tell), 100, true, 0);
    RecordTarget("Sprung / Optuna add_trials (bulk) throughput", ">= 100",
                 Median(small_same) / Median(add_trials), 100, true, 1);
  }
}

}  // namespace sprung::bench
