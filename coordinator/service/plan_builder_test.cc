// BuildStudyPlan's budget limit: it holds whether the budget is given (max_evaluations) or
// implied by the algorithm's generations, so an absurd spec is refused before it is stored.
#include "coordinator/service/plan_builder.h"

#include <string>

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

}  // namespace
}  // namespace sprung::coordinator
