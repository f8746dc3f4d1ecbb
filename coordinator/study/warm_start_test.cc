// LoadWarmStart against the in-memory store: stored evaluations become prior points in this
// plan's variable order and objective space, by the same scoring rule as fresh ones.
#include "coordinator/study/warm_start.h"

#include <gtest/gtest.h>

#include "storage/memory/memory_study_store.h"

namespace sprung::coordinator {
namespace {

storage::EvaluationRecord Evaluation(int64_t id, std::map<std::string, double> params,
                                     std::map<std::string, double> metrics,
                                     const std::string& status = "ok") {
  storage::EvaluationRecord e;
  e.eval_id = id;
  e.params = std::move(params);
  e.metrics = std::move(metrics);
  e.status = status;
  return e;
}

TEST(WarmStart, StoredEvaluationsArePriorPointsInThisPlansVariableOrderAndObjectiveSpace) {
  storage::MemoryStudyStore store;
  storage::StudyRecord earlier;
  earlier.id = "earlier";
  earlier.name = "earlier";
  earlier.owner = "test";
  ASSERT_TRUE(store.CreateStudy(earlier).ok());
  storage::GenerationCommit commit;
  commit.study_id = "earlier";
  // Stored out of id order; one failure; one without the variable "b"; one whose objective
  // metric is not finite; one outside this plan's bounds (a in [0, 1]).
  commit.evaluations = {
      Evaluation(3, {{"a", 0.3}, {"b", 3.0}}, {{"gain", 2.0}, {"travel", 0.05}}),
      Evaluation(1, {{"a", 0.1}, {"b", 1.0}}, {{"gain", 4.0}, {"travel", 0.01}, {"x", 9}}),
      Evaluation(2, {{"a", 0.2}, {"b", 2.0}}, {}, "failed"),
      Evaluation(4, {{"a", 0.4}}, {{"gain", 1.0}, {"travel", 0.0}}),
      Evaluation(5, {{"a", 0.5}, {"b", 5.0}}, {{"gain", NAN}, {"travel", 0.0}}),
      Evaluation(6, {{"a", 1.5}, {"b", 5.0}}, {{"gain", 9.0}, {"travel", 0.0}})};
  ASSERT_TRUE(store.CommitGeneration(commit).ok());

  StudyPlan plan;
  plan.problem.variables = {Variable{"b", 0, 10, false, {}}, Variable{"a", 0, 1, false, {}}};
  plan.problem.num_objectives = 1;
  plan.problem.num_constraints = 1;
  plan.objectives = {ObjectiveDef{"gain", /*maximize=*/true}};
  plan.constraints = {ConstraintDef{"travel", /*less_equal=*/true, 0.04}};
  const ObjectiveScaling scaling(plan.objectives, {});

  absl::StatusOr<PriorPoints> prior = LoadWarmStart(store, plan, {"earlier"}, scaling);
  ASSERT_TRUE(prior.ok()) << prior.status();
  ASSERT_EQ(prior->size(), 4u);  // id 4 lacks "b", id 6 is out of bounds
  EXPECT_EQ((*prior)[0].first, (std::vector<double>{1.0, 0.1}));
  ASSERT_TRUE((*prior)[0].second.ok);
  EXPECT_EQ((*prior)[0].second.objectives, std::vector<double>{-4.0});  // maximised: negated
  EXPECT_EQ((*prior)[0].second.violations, std::vector<double>{0.0});
  EXPECT_FALSE((*prior)[1].second.ok);  // id 2, stored as failed
  EXPECT_EQ((*prior)[2].first, (std::vector<double>{3.0, 0.3}));
  ASSERT_TRUE((*prior)[2].second.ok);
  EXPECT_NEAR((*prior)[2].second.violations[0], 0.01, 1e-15);  // 0.05 - 0.04
  EXPECT_FALSE((*prior)[3].second.ok);  // id 5, objective not finite

  EXPECT_TRUE(absl::IsNotFound(LoadWarmStart(store, plan, {"gone"}, scaling).status()));
}

}  // namespace
}  // namespace sprung::coordinator
