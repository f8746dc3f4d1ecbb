// Section "Coordinator replicas": the evaluations per second stored by 1, 2 and 3
// sprung-coordinator processes on one PostgreSQL, each running its own ZDT1 study (evaluations
// cost next to nothing) through the same three workers. Issue 19's throughput target: 50,000
// evaluations / s stored.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "bench/bench_util.h"
#include "bench/sections.h"
#include "cli/client/studies_client.h"
#include "storage/postgres/testing/local_postgres.h"
#include "tests/support/coordinator_process.h"
#include "tests/support/reliability/study_checks.h"
#include "tests/support/worker_process.h"

namespace sprung::bench {
namespace {

constexpr int kVariables = 30;
constexpr int kWorkers = 3;

v1::StudySpec Zdt1Spec(int seed, int population, int generations) {
  v1::StudySpec spec =
      testing::ZdtStudy(absl::StrCat("zdt1-", seed), population, generations, kVariables);
  spec.set_seed(seed);
  spec.set_batch_size(64);
  return spec;
}

// Stored evaluations per second over all studies, from the first submission to the last
// completion; NAN when a study did not complete.
double RunReplicas(pgtest::LocalPostgres& pg, const std::vector<std::string>& workers, int replicas,
                   int population, int generations) {
  auto db = pg.CreateUniqueDatabase(absl::StrCat("replicas", replicas));
  if (!db.ok()) return NAN;
  std::vector<std::unique_ptr<testing::CoordinatorProcess>> coordinators;
  for (int r = 0; r < replicas; ++r) {
    testing::CoordinatorProcessOptions options;
    options.db = *db;
    options.workers = workers;
    options.extra_args = {"--replica-id", absl::StrCat("replica-", r), "--lease-ttl", "15"};
    auto started = testing::CoordinatorProcess::Start(options);
    if (!started.ok()) {
      Progress(absl::StrCat("replicas: ", started.status().ToString()));
      return NAN;
    }
    coordinators.push_back(*std::move(started));
  }
  std::vector<std::unique_ptr<cli::StudiesClient>> clients;
  for (const auto& c : coordinators) {
    clients.push_back(std::make_unique<cli::StudiesClient>(c->address()));
  }
  const absl::Time start = absl::Now();
  std::vector<std::string> ids;
  // Each submitted to its own replica, which is also the least loaded one when it arrives.
  for (int r = 0; r < replicas; ++r) {
    auto study = clients[r]->Create(Zdt1Spec(r + 1, population, generations));
    if (!study.ok()) return NAN;
    ids.push_back(study->id());
  }
  int64_t total = 0;
  for (const std::string& id : ids) {
    for (;;) {
      auto s = clients[0]->Get(id);
      if (!s.ok()) return NAN;
      if (s->state() == v1::COMPLETED) {
        total += s->evaluations_done();
        break;
      }
      if (s->state() == v1::FAILED || s->state() == v1::CANCELLED) return NAN;
      absl::SleepFor(absl::Milliseconds(5));
    }
  }
  return static_cast<double>(total) / absl::ToDoubleSeconds(absl::Now() - start);
}

}  // namespace

void RunReplicaSection(const SuiteOptions& options) {
  std::cout << "### Coordinator replicas: separate studies on one PostgreSQL\n\n";
  auto pg = pgtest::LocalPostgres::Shared();
  if (!pg.ok()) {
    std::cout << "Skipped: no local PostgreSQL (" << pg.status() << ").\n\n";
    return;
  }
  auto workers = StartLocalWorkers(kWorkers);
  if (!workers.ok()) {
    std::cout << "Skipped: " << workers.status() << "\n\n";
    return;
  }
  const int population = options.quick ? 100 : 200;
  const int generations = options.quick ? 10 : 50;
  const int runs = options.quick ? 1 : 3;
  std::vector<std::vector<std::string>> rows;
  double best = 0;
  for (int replicas = 1; replicas <= 3; ++replicas) {
    std::vector<double> rates;
    for (int r = 0; r < runs; ++r) {
      Progress(absl::StrCat("replicas: ", replicas, " coordinators, run ", r + 1, " of ", runs));
      rates.push_back(RunReplicas(**pg, workers->addresses, replicas, population, generations));
    }
    const double median = Median(rates);
    best = std::max(best, median);
    rows.push_back({std::to_string(replicas), Fixed(median, 0), Fixed(median / replicas, 0)});
  }
  std::cout << absl::StrFormat(
      "Each coordinator (a `sprung-coordinator` process, `--lease-ttl 15`) runs one NSGA-II "
      "study of ZDT1 with %d variables, population %d, %d generations, batches of 64, through "
      "the same %d workers (`--threads 1`) on loopback; every generation is committed to one "
      "PostgreSQL. Stored evaluations per second over all studies, from the first submission "
      "to the last completion; median of %d runs.\n\n",
      kVariables, population, generations, kWorkers, runs);
  PrintTable({"coordinators", "evaluations / s stored", "per coordinator"}, rows);
  RecordTarget(
      "Stored evaluations / s, ZDT1 through workers with PostgreSQL (best of 1-3 "
      "coordinators)",
      ">= 50000", best, 50000, /*higher_is_better=*/true, 0);
}

}  // namespace sprung::bench
