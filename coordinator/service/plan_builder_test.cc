// BuildStudyPlan's budget limit: it holds whether the budget is given (max_evaluations) or
// implied by the algorithm's generations, so an absurd spec is refused before it is stored.
#include "coordinator/service/plan_builder.h"

#include <string>

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "google/protobuf/util/json_util.h"
#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

using ::testing::HasSubstr;

v1::StudySpec Spec(const std::string& algorithm) {
  v1::StudySpec spec;
  const std::string text = R"({"model": {"topology": "zdt1", "parameters": {"n": 2}},
    "variables": [{"name": "x1", "lower": 0, "upper": 1}, {"name": "x2", "lower": 0, "upper": 1}],
    "objectives": [{"name": "f1", "metric": {"output": "f1", "kind": "value"}},
                   {"name": "f2", "metric": {"output": "f2", "kind": "value"}}],
    "algorithm": )" + algorithm + "}";
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(text, &spec).ok()) << text;
  return spec;
}

TEST(PlanBudget, GenerationsImplyingMoreThanTheLimitAreRefusedNamingTheField) {
  auto miga = BuildStudyPlan(Spec(R"({"miga": {"generations": 2000000000}})"), "s");
  EXPECT_EQ(miga.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(miga.status().message()), HasSubstr("algorithm.miga.generations"));
  EXPECT_THAT(std::string(miga.status().message()), HasSubstr("200000000000 evaluations"));

  auto nsga2 = BuildStudyPlan(
      Spec(R"({"nsga2": {"population_size": 100, "generations": 200000}})"), "s");
  EXPECT_EQ(nsga2.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(nsga2.status().message()), HasSubstr("algorithm.nsga2.generations"));
}

TEST(PlanBudget, ABudgetWithinTheLimitIsAcceptedAndCapsTheGenerations) {
  auto capped = BuildStudyPlan(Spec(R"({"nsga2": {"population_size": 100, "generations": 200000}},
    "max_evaluations": 5000)"), "s");
  ASSERT_TRUE(capped.ok()) << capped.status();
  EXPECT_EQ((*capped)->evaluations_total, 5000);
  auto plain = BuildStudyPlan(Spec(R"({"nsga2": {"population_size": 8, "generations": 3}})"), "s");
  ASSERT_TRUE(plain.ok()) << plain.status();
  EXPECT_EQ((*plain)->evaluations_total, 24);
}

// algorithm.bayesian: max_evaluations caps the budget; bad options are refused under the spec's
// own field names; the algorithm built is the Bayesian optimiser (a 2-objective study does not
// fall back to NSGA-II).
TEST(PlanBayesian, TheBudgetIsCappedAndBadOptionsAreRefusedNamingTheSpecField) {
  auto plan = BuildStudyPlan(Spec(R"({"bayesian": {"evaluations": 80, "batch_size": 2}},
    "max_evaluations": 30)"), "s");
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_EQ((*plan)->evaluations_total, 30);
  auto algorithm = (*plan)->make_algorithm();
  ASSERT_TRUE(algorithm.ok()) << algorithm.status();
  const std::vector<CandidatePoint> first = (*algorithm)->Ask();
  EXPECT_EQ(first.size(), 5u);  // the Latin hypercube of 2 d + 1 points
  const auto bad_budget = BuildStudyPlan(Spec(R"({"bayesian": {"evaluations": 0}})"), "s");
  EXPECT_EQ(bad_budget.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(bad_budget.status().message()),
              HasSubstr("algorithm.bayesian.evaluations"));
  const auto bad_cap = BuildStudyPlan(Spec(R"({"bayesian": {"max_gp_points": 3}})"), "s");
  EXPECT_THAT(std::string(bad_cap.status().message()), HasSubstr("algorithm.bayesian.max_gp_points"));
  const auto big_batch = BuildStudyPlan(Spec(R"({"bayesian": {"batch_size": 100000}})"), "s");
  EXPECT_THAT(std::string(big_batch.status().message()),
              HasSubstr("algorithm.bayesian.batch_size"));
  const auto big_screen =
      BuildStudyPlan(Spec(R"({"bayesian": {"num_candidates": 2147483647}})"), "s");
  EXPECT_THAT(std::string(big_screen.status().message()),
              HasSubstr("algorithm.bayesian.num_candidates: 2147483647 is over the limit"));
  const auto big_budget = BuildStudyPlan(Spec(R"({"bayesian": {"evaluations": 20000}})"), "s");
  EXPECT_THAT(std::string(big_budget.status().message()),
              HasSubstr("algorithm.bayesian.evaluations: 20000 is over the limit of 10000"));
}

// algorithm.bayesian.enqueue: designs by variable name open the first Ask; a missing, unknown
// or out-of-bounds value is refused naming the entry.
TEST(PlanBayesian, EnqueuedDesignsOpenTheFirstAskAndBadOnesAreRefusedNamingTheEntry) {
  auto plan = BuildStudyPlan(
      Spec(R"({"bayesian": {"enqueue": [{"values": {"x2": 0.25, "x1": 0.75}}]}})"), "s");
  ASSERT_TRUE(plan.ok()) << plan.status();
  auto algorithm = (*plan)->make_algorithm();
  ASSERT_TRUE(algorithm.ok()) << algorithm.status();
  const std::vector<CandidatePoint> first = (*algorithm)->Ask();
  ASSERT_EQ(first.size(), 5u);
  EXPECT_EQ(first[0].x, (std::vector<double>{0.75, 0.25}));  // in the spec's variable order
  const std::vector<std::pair<std::string, std::string>> bad = {
      {R"({"x1": 0.5})", "enqueue[0].values: no value for 'x2'"},
      {R"({"x1": 0.5, "x2": 0.5, "x3": 1})", "enqueue[0].values: 'x3' is not a variable"},
      {R"({"x1": 1.5, "x2": 0.5})", "enqueue[0].values: x1 = 1.5 is outside [0, 1]"}};
  const auto over_budget = BuildStudyPlan(
      Spec(R"({"bayesian": {"evaluations": 1, "enqueue": [{"values": {"x1": 0, "x2": 0}},
                                                          {"values": {"x1": 1, "x2": 1}}]}})"),
      "s");
  EXPECT_THAT(std::string(over_budget.status().message()),
              HasSubstr("algorithm.bayesian.enqueue: 2 designs, more than the budget of 1"));
  for (const auto& [values, why] : bad) {
    auto refused = BuildStudyPlan(
        Spec(absl::StrCat(R"({"bayesian": {"enqueue": [{"values": )", values, "}]}}")), "s");
    EXPECT_EQ(refused.status().code(), absl::StatusCode::kInvalidArgument) << values;
    EXPECT_THAT(std::string(refused.status().message()), HasSubstr("algorithm.bayesian." + why));
  }
}

// Building simulates nothing: a nominal design the model refuses (a negative mass) is found
// only by CheckNominalDesign, which names the model.
TEST(PlanNominal, BuildingAcceptsWhatOnlyTheNominalSimulationRefuses) {
  v1::StudySpec spec;
  const std::string text = R"({"model": {"topology": "quarter_car", "parameters": {"ms": -10}},
    "variables": [{"name": "ks", "lower": 10000, "upper": 30000}],
    "scenarios": [{"name": "s", "duration": 1, "sample_rate": 100, "excitation": {"type": "sine",
                   "parameters": {"amplitude": 0.01, "frequency": 1.5}}}],
    "objectives": [{"name": "acc", "metric": {"output": "body_acc", "kind": "rms"}}]})";
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(text, &spec).ok());
  auto plan = BuildStudyPlan(spec, "s");
  ASSERT_TRUE(plan.ok()) << plan.status();
  const absl::Status nominal = CheckNominalDesign(**plan);
  EXPECT_EQ(nominal.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(nominal.message()), HasSubstr("model: "));
  EXPECT_THAT(std::string(nominal.message()), HasSubstr("ms"));

  (*spec.mutable_model()->mutable_parameters())["ms"] = 300;
  auto good = BuildStudyPlan(spec, "s");
  ASSERT_TRUE(good.ok()) << good.status();
  EXPECT_TRUE(CheckNominalDesign(**good).ok());
}

}  // namespace
}  // namespace sprung::coordinator
