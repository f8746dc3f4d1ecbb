// Section "Coordinator limit": a study whose evaluations cost next to nothing (ZDT1, 30
// variables), so the figure is what the coordinator itself sustains: NSGA-II's ask/tell, the
// dispatch to workers over gRPC, and one PostgreSQL commit per generation.
#include <iostream>
#include <memory>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "bench/bench_util.h"
#include "bench/sections.h"
#include "common/status_macros.h"
#include "coordinator/dispatch/grpc/grpc_evaluator.h"
#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/study/study_runner.h"
#include "coordinator/study/testing/zdt1_plan.h"
#include "storage/memory/memory_study_store.h"
#include "storage/postgres/postgres_study_store.h"
#include "storage/postgres/testing/local_postgres.h"
#include "tests/support/worker_process.h"
#include "worker/sim/benchmarks/problems.h"

namespace sprung::bench {
namespace {

using coordinator::StudyPlan;

constexpr int kVariables = 30;

std::unique_ptr<StudyPlan> Zdt1Plan(const std::string& id, int population, int generations,
                                    int batch) {
  return coordinator::testing::Zdt1Plan(id, {.variables = kVariables,
                                              .population = population,
                                              .generations = generations,
                                              .batch_size = batch});
}

// Evaluations per second of a whole study run by a StudyRunner.
double RunStudy(storage::StudyStore& store, coordinator::Evaluator& evaluator,
                const StudyPlan& plan) {
  storage::StudyRecord record;
  record.id = plan.study_id;
  record.name = "zdt1";
  record.owner = "bench";
  record.spec = "bench";
  record.spec_json = "{}";
  record.evaluations_total = plan.evaluations_total;
  if (!store.CreateStudy(record).ok()) return NAN;
  coordinator::ProgressHub hub(coordinator::Progress{});
  coordinator::StudyRunner runner(plan, &store, &evaluator, &hub);
  const double t = TimeSeconds([&] {
    runner.Start();
    runner.Join();
  });
  const coordinator::Progress last = hub.Latest();
  if (last.state != storage::StudyState::kCompleted || last.evaluations_done != plan.evaluations_total) {
    Progress(absl::StrCat("coordinator: study ", plan.study_id, " ended: ", last.message));
    return NAN;
  }
  return plan.evaluations_total / t;
}

// NSGA-II alone, evaluating ZDT1 inline: the ceiling the algorithm sets.
double AlgorithmOnly(int population, int generations) {
  auto plan = Zdt1Plan("alg", population, generations, 1);
  auto algorithm = plan->make_algorithm();
  const sim::BenchmarkProblem* zdt1 = sim::FindBenchmarkProblem("zdt1");
  if (!algorithm.ok() || zdt1 == nullptr) return NAN;
  const double t = TimeSeconds([&] {
    while (!(*algorithm)->Done()) {
      std::vector<coordinator::PointResult> results;
      for (const coordinator::CandidatePoint& c : (*algorithm)->Ask()) {
        coordinator::PointResult r;
        r.id = c.id;
        r.objectives.resize(2);
        zdt1->evaluate(c.x, r.objectives);
        results.push_back(std::move(r));
      }
      if (!(*algorithm)->Tell(results).ok()) return;
    }
  });
  return static_cast<double>(population) * generations / t;
}

}  // namespace

void RunCoordinatorSection(const SuiteOptions& options) {
  std::cout << "### Coordinator limit: near-zero-cost evaluations (ZDT1)\n\n";
  auto pg = pgtest::LocalPostgres::Shared();
  if (!pg.ok()) {
    std::cout << "Skipped: no local PostgreSQL (" << pg.status() << ").\n\n";
    return;
  }
  auto db = (*pg)->CreateUniqueDatabase("coordinator_bench");
  auto store = db.ok() ? storage::PostgresStudyStore::Connect(*db, {})
                       : absl::StatusOr<std::unique_ptr<storage::PostgresStudyStore>>(db.status());
  if (!store.ok()) {
    std::cout << "Skipped: " << store.status() << "\n\n";
    return;
  }
  const int workers = 3;
  auto started = StartLocalWorkers(workers);
  if (!started.ok()) {
    std::cout << "Skipped: " << started.status() << "\n\n";
    return;
  }
  coordinator::GrpcEvaluatorOptions grpc_options;
  grpc_options.targets = started->addresses;
  auto grpc = coordinator::GrpcEvaluator::Create(grpc_options);
  if (!grpc.ok()) {
    std::cout << "Skipped: " << grpc.status() << "\n\n";
    return;
  }
  coordinator::InProcessEvaluator in_process(2);

  const int population = options.quick ? 100 : 200;
  const int generations = options.quick ? 5 : 25;
  const int runs = options.quick ? 1 : 3;
  storage::MemoryStudyStore memory;
  std::vector<double> alone, local, remote_memory, remote_small, remote_large;
  for (int r = 0; r < runs; ++r) {
    Progress(absl::StrCat("coordinator: run ", r + 1, " of ", runs));
    alone.push_back(AlgorithmOnly(population, generations));
    local.push_back(RunStudy(**store, in_process,
                             *Zdt1Plan(absl::StrCat("local", r), population, generations, 50)));
    remote_memory.push_back(RunStudy(
        memory, **grpc, *Zdt1Plan(absl::StrCat("mem64_", r), population, generations, 64)));
    remote_small.push_back(RunStudy(
        **store, **grpc, *Zdt1Plan(absl::StrCat("grpc16_", r), population, generations, 16)));
    remote_large.push_back(RunStudy(
        **store, **grpc, *Zdt1Plan(absl::StrCat("grpc64_", r), population, generations, 64)));
  }
  std::cout << absl::StrFormat(
      "NSGA-II, population %d, %d generations (%d evaluations) of ZDT1 with %d variables; "
      "%d workers (`--threads 1`) on loopback; median of %d runs; every study commits each "
      "generation (evaluations, front, checkpoint) to PostgreSQL.\n\n",
      population, generations, population * generations, kVariables, workers, runs);
  PrintTable({"configuration", "evaluations / s"},
             {{"NSGA-II ask/tell alone, ZDT1 inline (no runner, no store)", Fixed(Median(alone), 0)},
              {"StudyRunner + InProcessEvaluator(2) + PostgreSQL", Fixed(Median(local), 0)},
              {absl::StrFormat("StudyRunner + GrpcEvaluator (%d workers, batch 64) + in-memory "
                               "store (no database)",
                               workers),
               Fixed(Median(remote_memory), 0)},
              {absl::StrFormat("StudyRunner + GrpcEvaluator (%d workers, batch 16) + PostgreSQL",
                               workers),
               Fixed(Median(remote_small), 0)},
              {absl::StrFormat("StudyRunner + GrpcEvaluator (%d workers, batch 64) + PostgreSQL",
                               workers),
               Fixed(Median(remote_large), 0)}});
}

}  // namespace sprung::bench
