#include "coordinator/algorithms/nsga2.h"

#include <cstdio>
#include <numeric>

#include "coordinator/algorithms/pareto.h"
#include "coordinator/algorithms/test_util.h"
#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

using test_util::FrontHypervolume;
using test_util::MakeBenchmark;
using test_util::RunStudy;

std::unique_ptr<Nsga2> MakeNsga2(const Problem& problem, Nsga2Options options) {
  absl::StatusOr<std::unique_ptr<Nsga2>> a = Nsga2::Create(problem, options);
  EXPECT_TRUE(a.ok()) << a.status();
  return a.ok() ? std::move(a).value() : nullptr;
}

// Mean front hypervolume over `seeds` runs of the default budget (100 x 100).
double MeanHypervolume(const std::string& name, const std::vector<double>& reference, int seeds,
                       Nsga2Options options = {}) {
  const test_util::Benchmark b = MakeBenchmark(name);
  double sum = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    options.seed = seed;
    std::unique_ptr<Nsga2> a = MakeNsga2(b.problem, options);
    RunStudy(*a, b);
    const double hv = FrontHypervolume(*a, reference);
    std::printf("%s seed %d: hypervolume %.4f, front %zu\n", name.c_str(), seed, hv,
                a->Front().size());
    sum += hv;
  }
  return sum / seeds;
}

// The yardstick (docs/references.md, Optimiser references): optimum 120 + 2/3 (121 minus the
// 1/3 under f2 = 1 - sqrt(f1)); pagmo2's NSGA-II reaches about 120.50
// with this budget (population 100, 10,000 evaluations).
TEST(Nsga2, ReachesZdt1HypervolumeOf120Point4WithTenThousandEvaluations) {
  const double mean = MeanHypervolume("zdt1", {11.0, 11.0}, 5);
  std::printf("zdt1 mean hypervolume %.4f\n", mean);
  EXPECT_GE(mean, 120.4);
  EXPECT_LE(mean, 120.0 + 2.0 / 3.0);
}

// ZDT2's front is concave: optimum 121 - 2/3 with reference (11, 11) (the area under
// f2 = 1 - f1^2 is 2/3). A run that loses the
// front's extent and collapses onto (0, 1), NSGA-II's known failure here, scores 110; 119 is
// within 1.1 % of the optimum (these seeds measure 119.78).
TEST(Nsga2, ApproachesTheConcaveZdt2Front) {
  const double mean = MeanHypervolume("zdt2", {11.0, 11.0}, 3);
  EXPECT_GE(mean, 119.0);
  EXPECT_LE(mean, 121.0 - 2.0 / 3.0);
}

// ZDT3's front is disconnected; its optimum with reference (11, 11) is about 128.78 (these
// seeds measure 128.54; 128.3 allows for a lost segment's sliver, not a lost segment).
TEST(Nsga2, ApproachesTheDisconnectedZdt3Front) {
  const double mean = MeanHypervolume("zdt3", {11.0, 11.0}, 3);
  EXPECT_GE(mean, 128.3);
  EXPECT_LE(mean, 128.78);
}

// DTLZ2's front is the unit sphere in the positive octant: with reference (2, 2, 2) the
// optimum is 8 - pi/6 = 7.4764.
TEST(Nsga2, CoversTheThreeObjectiveDtlz2Sphere) {
  const double mean = MeanHypervolume("dtlz2", {2.0, 2.0, 2.0}, 2);
  EXPECT_GE(mean, 7.2);
  EXPECT_LE(mean, 8.0 - 3.14159265358979 / 6.0);
}

TEST(Nsga2, FrontIsNonDominatedAndFeasibleAfterEveryGeneration) {
  const test_util::Benchmark b = MakeBenchmark("binh_korn");
  Nsga2Options options;
  options.population_size = 40;
  options.generations = 30;
  std::unique_ptr<Nsga2> a = MakeNsga2(b.problem, options);
  while (!a->Done()) {
    ASSERT_TRUE(a->Tell(test_util::EvaluateAll(b, a->Ask())).ok());
    const std::vector<FrontMember> front = a->Front();
    ASSERT_FALSE(front.empty()) << "generation " << a->Generation();
    for (const FrontMember& p : front) {
      for (double v : p.violations) EXPECT_EQ(v, 0.0);
      for (const FrontMember& q : front) EXPECT_FALSE(ParetoDominates(q.objectives, p.objectives));
    }
  }
  EXPECT_EQ(a->Generation(), 30);
}

TEST(Nsga2, AsksOneWholeGenerationWithSequentialIds) {
  const test_util::Benchmark b = MakeBenchmark("zdt1");
  Nsga2Options options;
  options.population_size = 10;
  options.num_islands = 3;
  options.generations = 3;
  std::unique_ptr<Nsga2> a = MakeNsga2(b.problem, options);
  int64_t expected_id = 0;
  for (int g = 0; g < 3; ++g) {
    const std::vector<CandidatePoint> batch = a->Ask();
    ASSERT_EQ(batch.size(), 30u);
    for (size_t k = 0; k < batch.size(); ++k) {
      EXPECT_EQ(batch[k].id, expected_id++);
      EXPECT_EQ(batch[k].generation, g);
      EXPECT_EQ(batch[k].island, static_cast<int>(k / 10));
      for (double x : batch[k].x) {
        EXPECT_GE(x, 0.0);
        EXPECT_LE(x, 1.0);
      }
    }
    EXPECT_EQ(a->Ask()[0].id, batch[0].id) << "re-asking returns the outstanding batch";
    ASSERT_TRUE(a->Tell(test_util::EvaluateAll(b, batch)).ok());
  }
  EXPECT_TRUE(a->Done());
  EXPECT_TRUE(a->Ask().empty());
}

TEST(Nsga2, IslandsWithRingMigrationStillReachTheZdt1Front) {
  Nsga2Options options;
  options.population_size = 25;
  options.num_islands = 4;
  options.migration_interval = 5;
  options.migrants = 2;
  const double mean = MeanHypervolume("zdt1", {11.0, 11.0}, 1, options);
  EXPECT_GE(mean, 120.0);
}

TEST(Nsga2, MigrationCarriesIndividualsToTheNextIslandOnTheInterval) {
  const test_util::Benchmark b = MakeBenchmark("zdt1", 5);
  Nsga2Options options;
  options.population_size = 8;
  options.num_islands = 3;
  options.migration_interval = 2;
  options.migrants = 1;
  std::unique_ptr<Nsga2> a = MakeNsga2(b.problem, options);
  auto foreign = [&](int island) {
    int count = 0;
    for (const Individual& ind : a->Population(island)) count += ind.island != island;
    return count;
  };
  RunStudy(*a, b, 1);  // generation 1: no migration yet
  for (int i = 0; i < 3; ++i) EXPECT_EQ(foreign(i), 0) << "island " << i;
  RunStudy(*a, b, 1);  // generation 2: one migrant arrives on every island
  for (int i = 0; i < 3; ++i) EXPECT_GE(foreign(i), 1) << "island " << i;
}

TEST(Nsga2OptionsValidate, NamesTheOffendingField) {
  struct Case {
    void (*mutate)(Nsga2Options&);
    const char* field;
  };
  const Case cases[] = {
      {[](Nsga2Options& o) { o.population_size = 2; }, "population_size"},
      {[](Nsga2Options& o) { o.generations = 0; }, "generations"},
      {[](Nsga2Options& o) { o.crossover_probability = 1.5; }, "crossover_probability"},
      {[](Nsga2Options& o) { o.crossover_eta = -1; }, "crossover_eta"},
      {[](Nsga2Options& o) { o.mutation_probability = -0.1; }, "mutation_probability"},
      {[](Nsga2Options& o) { o.mutation_eta = std::nan(""); }, "mutation_eta"},
      {[](Nsga2Options& o) { o.num_islands = 0; }, "num_islands"},
      {[](Nsga2Options& o) { o.migration_interval = 0; }, "migration_interval"},
      {[](Nsga2Options& o) { o.migrants = 100; }, "migrants"},
  };
  EXPECT_TRUE(Nsga2Options{}.Validate().ok());
  for (const Case& c : cases) {
    Nsga2Options o;
    c.mutate(o);
    const absl::Status s = o.Validate();
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << c.field;
    EXPECT_NE(s.message().find(c.field), std::string::npos) << s.message();
  }
}

TEST(Nsga2, CreateRefusesAnInvalidProblem) {
  Problem p;
  p.variables = {Variable{"k", 2.0, 1.0, false, {}}};
  const auto a = Nsga2::Create(p, Nsga2Options{});
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.status().message().find("\"k\""), std::string::npos) << a.status();
}

}  // namespace
}  // namespace sprung::coordinator
