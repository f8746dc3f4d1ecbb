// The loop, and virtual iteration, on a model the user defined (ModelSpec.definition), with names of the user's own:
// a corner whose body is "chassis", whose suspension is "strut", read through the outputs
// "chassis_acc", "strut_travel" and "strut_force". The truth's strut carries a bump stop the
// nominal definition lacks; the loop must name it at the user's site, recover ks and cs within
// 5 % and keep the definition in every step's model and in the result JSON.
#include <memory>

#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/io/result_json.h"
#include "coordinator/identification/testing/quarter_car.h"
#include "coordinator/identification/testing/virtual_iteration.h"
#include "gtest/gtest.h"
#include "worker/sim/model_definition.h"

namespace sprung::coordinator::identification {
namespace {

std::shared_ptr<const sim::ModelDefinition> Corner() {
  auto d = std::make_shared<sim::ModelDefinition>();
  d->name = "corner";
  d->parameters = {{"ks", "N/m", "strut spring", 29300.0, 0.0, 1e7},
                   {"cs", "N s/m", "strut damper", 3000.0, 0.0, 1e6}};
  d->bodies = {{"chassis", "395", {}, "", "", "", {}}, {"hub", "38", {}, "", "", "", {}}};
  d->inputs = {{"ground_motion", "", "", ""}};
  sim::DefinitionConnection strut;
  strut.name = "strut";
  strut.from = "chassis";
  strut.to = "hub";
  strut.elements = {{"linear_spring", "spring", {{"k", "ks"}}},
                    {"linear_damper", "damper", {{"c", "cs"}}}};
  sim::DefinitionConnection tyre;
  tyre.name = "tyre";
  tyre.from = "hub";
  tyre.to = "ground_motion";
  tyre.elements = {{"linear_spring", "tyre_k", {{"k", "290000"}}},
                   {"linear_damper", "tyre_c", {{"c", "3100"}}}};
  d->connections = {strut, tyre};
  d->outputs = {{"chassis_acc", "", "chassis", "", "", "", "z", "acceleration", 0.0},
                {"strut_travel", "", "", "", "strut", "", "", "deflection", 0.0},
                {"strut_force", "", "", "", "strut", "", "", "force", 0.0}};
  return d;
}

TEST(DefinedModelIdentification, FindsTheHiddenBumpStopAtTheUsersOwnSiteAndRecoversTheTruth) {
  testing::QuarterCarNames corner;
  corner.model.topology.clear();
  corner.model.definition = Corner();
  corner.input = "ground_motion";
  corner.connection = "strut";
  corner.body_acc = "chassis_acc";
  corner.travel = "strut_travel";
  corner.force = "strut_force";
  const IdentificationProblem p = testing::QuarterCarProblem(
      {{"bump_stop", "stop",
        {{"gap_compression", 0.012}, {"gap_rebound", 10.0}, {"k", 4.0e7}, {"exponent", 2.0}}}},
      corner);
  InProcessEvaluator evaluator(2);
  absl::StatusOr<IdentificationResult> r = Identify(p, evaluator);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_FALSE(r->effects.empty());
  EXPECT_EQ(r->effects[0], "bump_stop");
  EXPECT_LT(r->final_validation_error, 0.5 * r->initial_validation_error);
  const Step& last = r->steps.back();
  EXPECT_NEAR(testing::Value(last, "ks"), 29300.0, 0.05 * 29300.0);
  EXPECT_NEAR(testing::Value(last, "cs"), 3000.0, 0.05 * 3000.0);
  ASSERT_NE(last.model.definition, nullptr);
  EXPECT_EQ(last.model.definition->name, "corner");
  // The stored result keeps the definition, so the identified model can be reused as it is.
  const nlohmann::json j = ResultToJson(*r);
  EXPECT_EQ(j["steps"].back()["model"]["definition"]["name"], "corner");
  EXPECT_EQ(j["steps"].back()["model"]["definition"]["bodies"][0]["name"], "chassis");
  absl::StatusOr<IdentificationResult> back = ResultFromJson(j);
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_NE(back->steps.back().model.definition, nullptr);
  EXPECT_EQ(back->steps.back().model.definition->connections[0].name, "strut");
}

// Virtual iteration on the same user-defined corner: the ground motion rebuilt from the
// chassis acceleration it caused, the error falling every iteration to below 2 % of the
// target's RMS (as for the built-in quarter car, virtual_iteration_test.cc).
TEST(DefinedModelIdentification, VirtualIterationRebuildsTheInputOfAUserDefinedCorner) {
  sim::ModelSpec model;
  model.definition = Corner();
  absl::StatusOr<VirtualIterationResult> r =
      testing::IterateOnNoise(model, "ground_motion", "chassis_acc");
  ASSERT_TRUE(r.ok()) << r.status();
  testing::ExpectConvergesBelowTwoPercent(*r);
}

}  // namespace
}  // namespace sprung::coordinator::identification
