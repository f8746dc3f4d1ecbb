// Unit tests of the study runner against the in-memory store and the in-process evaluator.
// (The same paths with PostgreSQL and real workers are covered in tests/.)
#include "coordinator/study/study_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>

#include "absl/strings/str_cat.h"
#include "common/random.h"
#include "coordinator/algorithms/bayesian/bayesian.h"
#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/study/testing/zdt1_plan.h"
#include "storage/memory/memory_study_store.h"
#include "worker/sim/benchmarks/problems.h"

namespace sprung::coordinator {
namespace {

using storage::StudyState;

// ZDT1 with 6 variables, NSGA-II with 12 individuals for `generations` generations.
std::unique_ptr<StudyPlan> Zdt1Plan(const std::string& id, int generations = 5) {
  return testing::Zdt1Plan(id, {.generations = generations, .batch_size = 5});
}

storage::StudyRecord Record(const std::string& id, int64_t total) {
  storage::StudyRecord r;
  r.id = id;
  r.name = "zdt1";
  r.owner = "test";
  r.evaluations_total = total;
  return r;
}

// Runs a plan to its end and returns the final front's evaluation ids.
std::vector<int64_t> RunToEnd(storage::StudyStore& store, Evaluator& evaluator,
                              const StudyPlan& plan) {
  ProgressHub hub(Progress{});
  StudyRunner runner(plan, &store, &evaluator, &hub);
  runner.Start();
  runner.Join();
  EXPECT_TRUE(hub.Latest().Terminal());
  auto front = store.GetFront(plan.study_id, std::nullopt);
  EXPECT_TRUE(front.ok() && front->has_value());
  return front.ok() && front->has_value() ? (*front)->eval_ids : std::vector<int64_t>{};
}

TEST(StudyRunner, CompletesAndStoresEveryEvaluationOnceWithAFrontPerGeneration) {
  storage::MemoryStudyStore store;
  InProcessEvaluator evaluator(2);
  auto plan = Zdt1Plan("s1");
  ASSERT_TRUE(store.CreateStudy(Record("s1", plan->evaluations_total)).ok());
  ProgressHub hub(Progress{});
  StudyRunner runner(*plan, &store, &evaluator, &hub);
  runner.Start();
  runner.Join();
  const Progress last = hub.Latest();
  EXPECT_EQ(last.state, StudyState::kCompleted) << last.message;
  EXPECT_EQ(last.evaluations_done, 60);
  EXPECT_GT(last.hypervolume, 0.0);
  auto evals = store.ListEvaluations("s1", {});
  ASSERT_TRUE(evals.ok());
  ASSERT_EQ(evals->size(), 60u);
  for (size_t i = 0; i < evals->size(); ++i) {
    EXPECT_EQ((*evals)[i].eval_id, static_cast<int64_t>(i));
    EXPECT_EQ((*evals)[i].status, "ok");
    EXPECT_EQ((*evals)[i].objectives.size(), 2u);
  }
  for (int g = 0; g < 5; ++g) {
    auto f = store.GetFront("s1", g);
    ASSERT_TRUE(f.ok());
    EXPECT_TRUE(f->has_value()) << "generation " << g;
  }
  auto study = store.GetStudy("s1");
  ASSERT_TRUE(study.ok());
  EXPECT_EQ(study->state, StudyState::kCompleted);
}

TEST(StudyRunner, GivesTheSameFrontWhateverTheThreadCountAndBatchSize) {
  storage::MemoryStudyStore store_a, store_b;
  InProcessEvaluator one(1), three(3);
  auto plan_a = Zdt1Plan("a");
  auto plan_b = Zdt1Plan("a");
  plan_b->batch_size = 1;
  ASSERT_TRUE(store_a.CreateStudy(Record("a", 60)).ok());
  ASSERT_TRUE(store_b.CreateStudy(Record("a", 60)).ok());
  EXPECT_EQ(RunToEnd(store_a, one, *plan_a), RunToEnd(store_b, three, *plan_b));
}

// Abandons its runner (as a coordinator dying would) after `calls` evaluation calls.
class AbandoningEvaluator : public Evaluator {
 public:
  AbandoningEvaluator(Evaluator* inner, int calls) : inner_(inner), left_(calls) {}
  StudyRunner* runner = nullptr;
  absl::StatusOr<std::vector<Outcome>> Evaluate(const EvaluationJob& job,
                                                const std::vector<sim::Candidate>& c,
                                                const EvaluateControl& control) override {
    if (--left_ < 0) {
      runner->Abandon();
      return absl::CancelledError("abandoned");
    }
    return inner_->Evaluate(job, c, control);
  }

 private:
  Evaluator* inner_;
  std::atomic<int> left_;
};

TEST(StudyRunner, ResumedFromItsCheckpointEndsWithTheSameFrontAsAnUninterruptedRun) {
  InProcessEvaluator evaluator(2);
  storage::MemoryStudyStore reference_store;
  auto plan = Zdt1Plan("r");
  ASSERT_TRUE(reference_store.CreateStudy(Record("r", 60)).ok());
  const std::vector<int64_t> reference = RunToEnd(reference_store, evaluator, *plan);

  storage::MemoryStudyStore store;
  ASSERT_TRUE(store.CreateStudy(Record("r", 60)).ok());
  {
    AbandoningEvaluator dying(&evaluator, 3);
    ProgressHub hub(Progress{});
    StudyRunner runner(*plan, &store, &dying, &hub);
    dying.runner = &runner;
    runner.Start();
    runner.Join();
  }
  auto partial = store.ListEvaluations("r", {});
  ASSERT_TRUE(partial.ok());
  EXPECT_EQ(partial->size(), 36u);  // three whole generations committed
  EXPECT_EQ(store.GetStudy("r")->state, StudyState::kRunning);  // left resumable
  EXPECT_EQ(RunToEnd(store, evaluator, *plan), reference);
  EXPECT_EQ(store.ListEvaluations("r", {})->size(), 60u);
}

// A plan without a fixed reference point takes it from its first generation, which after a
// warm start may be one point: the prior's results count too. Here 20 stored ZDT1 points
// replace the 13-point initial design, the first generation is one model-chosen point, and the
// stored hypervolume must be that point's box up to the worst value of prior and point plus
// 10 % of their range (from the point alone it would be the 1 x 1 box).
TEST(StudyRunner, AWarmStartedStudysReferencePointSpansItsPriorPoints) {
  storage::MemoryStudyStore store;
  ASSERT_TRUE(store.CreateStudy(Record("earlier", 20)).ok());
  const sim::BenchmarkProblem* zdt1 = sim::FindBenchmarkProblem("zdt1");
  ASSERT_NE(zdt1, nullptr);
  storage::GenerationCommit earlier;
  earlier.study_id = "earlier";
  std::vector<std::vector<double>> values;  // every objective vector, prior and new
  Random rng(3);
  for (int k = 0; k < 20; ++k) {
    storage::EvaluationRecord e;
    e.eval_id = k;
    e.status = "ok";
    std::vector<double> x;
    for (int i = 1; i <= 6; ++i) {
      x.push_back(rng.UniformReal());
      e.params[absl::StrCat("x", i)] = x.back();
    }
    std::vector<double> f(2);
    zdt1->evaluate(x, f);
    e.metrics = {{"f1", f[0]}, {"f2", f[1]}};
    values.push_back(f);
    earlier.evaluations.push_back(e);
  }
  ASSERT_TRUE(store.CommitGeneration(earlier).ok());

  auto plan = Zdt1Plan("warm");
  plan->reference_point.clear();
  plan->kind = SearchDef{{"earlier"}};
  plan->evaluations_total = 1;
  BayesianOptions o;
  o.max_evaluations = 1;
  o.seed = 5;
  o.num_candidates = 200;
  o.refine_starts = 1;
  const Problem problem = plan->problem;
  plan->make_algorithm = [problem, o]() -> absl::StatusOr<std::unique_ptr<Algorithm>> {
    SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<BayesianOptimizer> a,
                            BayesianOptimizer::Create(problem, o));
    return std::unique_ptr<Algorithm>(std::move(a));
  };
  ASSERT_TRUE(store.CreateStudy(Record("warm", 1)).ok());
  InProcessEvaluator evaluator(1);
  RunToEnd(store, evaluator, *plan);

  auto stored = store.ListEvaluations("warm", {});
  ASSERT_TRUE(stored.ok());
  ASSERT_EQ(stored->size(), 1u);
  const std::vector<double> point = (*stored)[0].objectives;
  ASSERT_EQ(point.size(), 2u);
  values.push_back(point);
  std::vector<double> reference(2);
  for (int j = 0; j < 2; ++j) {
    double lo = values[0][j], hi = values[0][j];
    for (const auto& v : values) {
      lo = std::min(lo, v[j]);
      hi = std::max(hi, v[j]);
    }
    reference[j] = hi + 0.1 * (hi - lo);
  }
  auto front = store.GetFront("warm", 0);
  ASSERT_TRUE(front.ok() && front->has_value());
  const double expected = (reference[0] - point[0]) * (reference[1] - point[1]);
  EXPECT_NEAR((*front)->hypervolume, expected, 1e-12 * expected);
  EXPECT_GT(std::abs((*front)->hypervolume - 1.0), 0.1);  // not the point's own 1 x 1 box
}

TEST(StudyRunner, CancelStopsTheStudyAndMarksItCancelled) {
  storage::MemoryStudyStore store;
  InProcessEvaluator evaluator(1);
  auto plan = Zdt1Plan("c", 1000);
  ASSERT_TRUE(store.CreateStudy(Record("c", plan->evaluations_total)).ok());
  ProgressHub hub(Progress{});
  StudyRunner runner(*plan, &store, &evaluator, &hub);
  runner.Start();
  while (hub.Latest().evaluations_done < 24) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  runner.Cancel();
  runner.Join();
  EXPECT_EQ(hub.Latest().state, StudyState::kCancelled);
  EXPECT_EQ(store.GetStudy("c")->state, StudyState::kCancelled);
  EXPECT_LT(store.ListEvaluations("c", {})->size(), 12000u);
}

}  // namespace
}  // namespace sprung::coordinator
