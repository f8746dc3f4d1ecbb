// The cheap names a Decide call checks criteria against (NamesOf(spec), read from the spec
// alone) must be exactly those of the built plan, for every kind of study.
#include "coordinator/service/plan_decision.h"

#include <string>

#include "coordinator/service/plan_builder.h"
#include "gmock/gmock.h"
#include "google/protobuf/util/json_util.h"
#include "gtest/gtest.h"

namespace sprung::coordinator {
namespace {

using ::testing::HasSubstr;
using ::testing::UnorderedElementsAre;

v1::StudySpec Spec(const std::string& body) {
  v1::StudySpec spec;
  const std::string text = R"({"model": {"topology": "zdt1", "parameters": {"n": 3}},
    "objectives": [{"name": "f1", "metric": {"output": "f1", "kind": "value"}},
                   {"name": "f2", "metric": {"output": "f2", "kind": "value"}}],
    "constraints": [{"name": "c", "metric": {"output": "f1", "kind": "value"}, "bound": 0.9}],
    "metrics": [{"output": "f2", "kind": "value"}, {"name": "named", "output": "f1",
                 "kind": "value"}], )" + body + "}";
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(text, &spec).ok()) << text;
  return spec;
}

constexpr const char* kVariables = R"("variables": [{"name": "x1", "lower": 0, "upper": 1},
    {"name": "x2", "lower": 0, "upper": 1}, {"name": "x3", "lower": 0, "upper": 1}], )";

PlanNames BuiltNames(const v1::StudySpec& spec) {
  auto plan = BuildStudyPlan(spec, "s");
  EXPECT_TRUE(plan.ok()) << plan.status();
  return plan.ok() ? NamesOf(**plan, spec) : PlanNames{};
}

TEST(PlanNames, FromTheSpecAloneTheyEqualTheBuiltPlansForEveryKind) {
  const std::string vars = kVariables;
  const v1::StudySpec specs[] = {
      Spec(vars + R"("algorithm": {"nsga2": {"population_size": 8, "generations": 2}})"),
      Spec(vars + R"("algorithm": {"miga": {"islands": 2, "subpopulation_size": 4,
                                            "generations": 2}})"),
      Spec(vars + R"("algorithm": {"weighting": {"weights": [{"values": [1, 0]}],
          "miga": {"islands": 1, "subpopulation_size": 4, "generations": 2}}})"),
      Spec(vars + R"("algorithm": {"doe": {"levels": 2}})"),
      Spec(R"("algorithm": {"sweep": {"axes": [
          {"parameter": "x1", "start": 0.1, "stop": 0.9, "count": 3, "hold": {"x3": 0.5}},
          {"parameter": "x2", "start": 0.1, "stop": 0.9, "count": 3}]}})"),
  };
  for (const v1::StudySpec& spec : specs) {
    EXPECT_EQ(NamesOf(spec), BuiltNames(spec)) << spec.algorithm().DebugString();
  }
  const PlanNames sweep = NamesOf(specs[4]);
  EXPECT_THAT(sweep.criteria, UnorderedElementsAre("f1", "f2", "c", "f2/value", "named", "x1",
                                                   "x2", "x3"));
  ASSERT_TRUE(sweep.sweep_axes.has_value());
  EXPECT_THAT(*sweep.sweep_axes, testing::ElementsAre("x1", "x2"));
  EXPECT_FALSE(NamesOf(specs[0]).sweep_axes.has_value());
}

TEST(PlanNames, ADecisionNamingSomethingElseIsRefusedNamingTheCriterion) {
  const v1::StudySpec spec = Spec(std::string(kVariables) + R"("algorithm": {"nsga2": {}})");
  v1::DecisionSpec decision;
  decision.add_criteria()->set_name("f1");
  decision.add_criteria()->set_name("x9");
  auto def = BuildDecision(decision, "decision", NamesOf(spec));
  EXPECT_EQ(def.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(def.status().message()), HasSubstr("decision.criteria[1].name"));
  decision.mutable_criteria(1)->set_name("x2");
  EXPECT_TRUE(BuildDecision(decision, "decision", NamesOf(spec)).ok());
  decision.set_sweep_parameter("x1");
  EXPECT_THAT(std::string(BuildDecision(decision, "decision", NamesOf(spec)).status().message()),
              HasSubstr("only for sweep studies"));
}

}  // namespace
}  // namespace sprung::coordinator
