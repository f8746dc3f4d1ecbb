// Prepare(): request-level errors name the offending field.
#include <string>

#include "gtest/gtest.h"
#include "worker/sim/evaluate.h"
#include "worker/sim/evaluate_test_util.h"

namespace sprung::sim {
namespace {

using testing::QuarterCarSine;

std::string PrepareError(const EvaluateInput& input) {
  absl::StatusOr<std::unique_ptr<PreparedRequest>> p = Prepare(input);
  if (p.ok()) return "OK";
  EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument) << p.status();
  return std::string(p.status().message());
}

TEST(Prepare, AcceptsAWellFormedQuarterCarRequest) {
  EXPECT_EQ(PrepareError(QuarterCarSine(2.0, 0.01, 10.0)), "OK");
}

TEST(Prepare, UnknownTopologyIsInvalidArgumentNamingModelTopology) {
  EvaluateInput in = QuarterCarSine(2.0, 0.01, 10.0);
  in.model.topology = "x";
  EXPECT_EQ(PrepareError(in).rfind("model.topology: unknown topology 'x' (known: quarter_car, ", 0),
            0u)
      << PrepareError(in);
  in.model.topology = "quarter_kar";
  EXPECT_EQ(PrepareError(in).rfind("model.topology: unknown topology 'quarter_kar' (did you mean "
                                   "'quarter_car'? known: quarter_car, ",
                                   0),
            0u)
      << PrepareError(in);
}

TEST(Prepare, UnknownOutputIsInvalidArgumentNamingTheMetricAndModel) {
  EvaluateInput in = QuarterCarSine(2.0, 0.01, 10.0);
  in.metrics[0].output = "y";
  EXPECT_EQ(PrepareError(in).rfind("metrics[0].output: unknown output 'y' of model quarter_car "
                                   "(known: body_disp, body_vel, body_acc, ",
                                   0),
            0u)
      << PrepareError(in);
  in.metrics[0].output = "body_acc_";
  EXPECT_NE(PrepareError(in).find("did you mean 'body_acc'?"), std::string::npos)
      << PrepareError(in);
}

TEST(Prepare, UnknownMetricKindIsInvalidArgumentNamingMetricsKind) {
  EvaluateInput in = QuarterCarSine(2.0, 0.01, 10.0);
  in.metrics[0].kind = "rmss";
  EXPECT_EQ(PrepareError(in).rfind("metrics[0].kind: ", 0), 0u) << PrepareError(in);
}

TEST(Prepare, DuplicateScenarioAndMetricNamesAreRefused) {
  EvaluateInput in = QuarterCarSine(2.0, 0.01, 10.0);
  in.scenarios.push_back(in.scenarios[0]);
  EXPECT_EQ(PrepareError(in), "scenarios[1].name: duplicate 'sine'");
  in = QuarterCarSine(2.0, 0.01, 10.0);
  in.metrics.push_back(in.metrics[0]);
  EXPECT_EQ(PrepareError(in), "metrics[1].name: duplicate metric name 'sine/body_disp/max_abs'");
}

TEST(Prepare, MetricScenarioMustExistAndIsRequiredWithSeveralScenarios) {
  EvaluateInput in = QuarterCarSine(2.0, 0.01, 10.0);
  in.metrics[0].scenario = "bump";
  EXPECT_EQ(PrepareError(in), "metrics[0].scenario: unknown scenario 'bump' (known: sine)");
  in.metrics[0].scenario = "Sine";
  EXPECT_EQ(PrepareError(in),
            "metrics[0].scenario: unknown scenario 'Sine' (did you mean 'sine'? known: sine)");
  in = QuarterCarSine(2.0, 0.01, 10.0);
  in.scenarios.push_back(in.scenarios[0]);
  in.scenarios[1].name = "other";
  EXPECT_EQ(PrepareError(in),
            "metrics[0].scenario: required when the request has several scenarios");
}

TEST(Prepare, UnknownConnectionElementTypeRoleAndFixedParameterAreRefused) {
  EvaluateInput in = QuarterCarSine(2.0, 0.01, 10.0);
  in.model.connections = {{"chassis", false, {}}};
  EXPECT_EQ(PrepareError(in),
            "model.connections[0].name: unknown connection 'chassis' of model quarter_car "
            "(known: suspension, tyre)");
  in.model.connections = {{"tyre", false, {{"bump_stopp", "bs", {}}}}};
  EXPECT_EQ(PrepareError(in).rfind("model.connections[0].elements[0].type: unknown element type "
                                   "'bump_stopp' (did you mean 'bump_stop'? nearest of ",
                                   0),
            0u)
      << PrepareError(in);
  in.model.connections = {{"tyre", false, {{"linear_spring", "extra", {{"kk", 1.0}}}}}};
  EXPECT_EQ(PrepareError(in),
            "model.connections[0].elements[0].parameters.kk: unknown role "
            "'kk' of element type linear_spring (did you mean 'k'? known: k)");
  in.model.connections = {{"tyre", false, {{"linear_spring", "spring", {}}}}};
  EXPECT_EQ(PrepareError(in).rfind("model.connections[0].elements[0].name: duplicate", 0), 0u);
  in.model.connections.clear();
  in.model.parameters = {{"mass", 300.0}};
  EXPECT_EQ(PrepareError(in),
            "model.parameters.mass: unknown parameter 'mass' of model quarter_car (known: ms, "
            "mu, ks, cs, kt, ct)");
}

TEST(Prepare, ScenarioFieldsAreCheckedWithTheirPaths) {
  EvaluateInput in = QuarterCarSine(2.0, 0.01, 10.0);
  in.scenarios[0].duration = -1.0;
  EXPECT_EQ(PrepareError(in), "scenarios[0].duration: must be positive and finite (got -1 s)");
  in = QuarterCarSine(2.0, 0.01, 10.0);
  in.scenarios[0].channels["front"] = in.scenarios[0].excitation;
  EXPECT_EQ(PrepareError(in),
            "scenarios[0].channels.front: unknown input channel 'front' of model quarter_car "
            "(known: road)");
  in = QuarterCarSine(2.0, 0.01, 10.0);
  in.scenarios[0].excitation.type = "bumpp";
  EXPECT_EQ(PrepareError(in).rfind("scenarios[0].excitation.type: unknown excitation type "
                                   "'bumpp' (did you mean 'bump'? known: ",
                                   0),
            0u)
      << PrepareError(in);
  in.scenarios[0].excitation.type = "";
  EXPECT_EQ(PrepareError(in),
            "scenarios[0].excitation.type: empty; input channel 'road' needs "
            "an excitation");
  in.scenarios.clear();
  EXPECT_EQ(PrepareError(in), "scenarios: dynamic model quarter_car needs at least one scenario");
}

TEST(Prepare, SolverSettingsAreCheckedWithTheirPaths) {
  EvaluateInput in = QuarterCarSine(2.0, 0.01, 10.0);
  in.scenarios[0].solver = {"adaptive", 1e-6, 1e-9, 1e-3};
  EXPECT_EQ(PrepareError(in), "OK");
  in.scenarios[0].solver = {"dopri", 0.0, 0.0, 0.0};
  EXPECT_EQ(PrepareError(in),
            "scenarios[0].solver.method: unknown method 'dopri' (known: auto, adaptive, "
            "implicit, exact, rk4, fixed)");
  in.scenarios[0].solver = {"implicit", 1e-6, 1e-9, 1e-3};
  EXPECT_EQ(PrepareError(in), "OK");
  in.scenarios[0].solver = {"", 0.5, 0.0, 0.0};
  EXPECT_EQ(PrepareError(in), "scenarios[0].solver.rtol: must be in (0, 0.1] (got 0.5)");
  in.scenarios[0].solver = {"", 0.0, -1e-9, 0.0};
  EXPECT_EQ(PrepareError(in), "scenarios[0].solver.atol: must be positive and finite (got -1e-09)");
  in.scenarios[0].solver = {"", 0.0, 0.0, -2.0};
  EXPECT_EQ(PrepareError(in), "scenarios[0].solver.max_step: must be positive and finite (got -2 s)");
  in.scenarios[0].solver = {"", 0.0, 0.0, 0.0, -1e-6};
  EXPECT_EQ(PrepareError(in),
            "scenarios[0].solver.min_step: must be positive and finite (got -1e-06 s)");
  in.scenarios[0].solver = {"rk4", 0.0, 0.0, 1e-4, 2e-4};
  EXPECT_EQ(PrepareError(in), "scenarios[0].solver.min_step: must not exceed the RK4 step bound "
                              "max_step 0.0001 s (got 0.0002 s)");
}

TEST(Prepare, SeriesOutputMustExist) {
  EvaluateInput in = QuarterCarSine(2.0, 0.01, 10.0);
  in.series.push_back({"sine", "pitch_angle"});
  EXPECT_EQ(PrepareError(in).rfind("series[0].output: unknown output 'pitch_angle' of model "
                                   "quarter_car (known: body_disp, ",
                                   0),
            0u)
      << PrepareError(in);
}

TEST(Prepare, StaticModelsTakeOnlyValueMetricsAndAnIntegerDimension) {
  EvaluateInput in;
  in.model.topology = "zdt1";
  in.metrics.push_back({});
  in.metrics[0].output = "f1";
  in.metrics[0].kind = "rms";
  EXPECT_EQ(PrepareError(in),
            "metrics[0].kind: static model zdt1 supports only kind 'value' (got 'rms')");
  in.metrics.clear();
  in.model.parameters = {{"n", 2.5}};
  EXPECT_EQ(PrepareError(in), "model.parameters.n: n = 2.5 must be an integer in [2, 1000]")
      << "bounds from the zdt1 problem";
}

}  // namespace
}  // namespace sprung::sim
