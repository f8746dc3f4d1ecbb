// The input_lag effect: a semi-active damper on the component rig whose force follows its
// command voltage through a first-order lag (tau 30 ms) that the nominal model does not have.
// The loop must name input_lag (not the output time_delay that imitates it), at least halve the
// validation error and recover tau and both dampings within 5 %. The truth is simulated with
// the command pre-filtered exactly as the engine filters it, and the raw command recorded.
#include <cmath>
#include <string>
#include <vector>

#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/testing/synthetic.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification {
namespace {

constexpr double kRate = 200.0;
constexpr double kTau = 0.03;

std::vector<double> Lagged(const std::vector<double>& u, double tau) {
  std::vector<double> y(u.size());
  y[0] = u[0];
  const double a = std::exp(-1.0 / (kRate * tau));
  for (std::size_t k = 1; k < u.size(); ++k) y[k] = a * y[k - 1] + (1.0 - a) * u[k];
  return y;
}

TEST(InputLagTest, ALaggedCommandIsNamedInputLagWithTauAndDampingsWithin5Percent) {
  const int n = static_cast<int>(6 * kRate);
  const std::vector<double> displacement = BandLimitedNoise(n, kRate, 0.5, 8.0, 0.005, 7);
  // A command 0.2-2 V varying at up to 8 Hz, so its lag matters.
  std::vector<double> command = BandLimitedNoise(n, kRate, 0.3, 8.0, 0.4, 8);
  for (double& u : command) u = std::clamp(1.1 + u, 0.2, 2.0);
  const sim::ModelSpec truth{
      "component_test",
      {{"scaled", false, {{"linear_damper", "field", {{"c", 3000.0}}}}}},
      {{"c", 2000.0}, {"k", 0.0}, {"f0", 0.0}}};
  SyntheticOptions options;
  options.sample_rate = kRate;
  absl::StatusOr<Record> record =
      SimulateRecord(truth, {{"displacement", displacement}, {"command", Lagged(command, kTau)}},
                     {"force"}, options, "rig");
  ASSERT_TRUE(record.ok()) << record.status();
  record->columns["command"] = command;  // what the rig's data logger saw

  IdentificationProblem p;
  p.name = "lagged semi-active damper";
  p.model = {"component_test",
             {{"scaled", false, {{"linear_damper", "field", {{"c", 1000.0}}}}}},
             {{"k", 0.0}, {"f0", 0.0}}};
  p.records = {*record};
  p.inputs = {{"displacement", "displacement"}, {"command", "command"}};
  p.outputs = {{"force", "force"}};
  p.parameters = {{"c", {}, 100.0, 20000.0, 1000.0}, {"cu", {"field.c"}, 0.0, 20000.0, 1000.0}};
  p.fit = {"rig", 0.5, 4.0};
  p.validation = {"rig", 4.0, 0.0};
  p.sites.connections = {"assembly"};
  p.sites.scaled_connection = "scaled";
  p.sites.deflection_output = "displacement";
  p.sites.force_output = "assembly_force";
  p.sites.command_output = "command";
  p.sites.lag_input = "command";
  p.budget.generations = 2;
  p.budget.islands = 2;
  p.budget.max_effects = 2;
  InProcessEvaluator evaluator(2);
  absl::StatusOr<IdentificationResult> r = Identify(p, evaluator);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_FALSE(r->effects.empty());
  EXPECT_EQ(r->effects[0], "input_lag");
  EXPECT_EQ(r->effects.size(), 1u) << r->effects[1];
  EXPECT_LT(r->final_validation_error, 0.5 * r->initial_validation_error);
  double tau = NAN, c = NAN, cu = NAN;
  for (const ParameterEstimate& e : r->steps.back().fit.parameters) {
    if (e.name == "input_lag.tau") tau = e.value;
    if (e.name == "c") c = e.value;
    if (e.name == "cu") cu = e.value;
  }
  std::printf("tau %.5f s, c %.1f, cu %.1f; validation %.4f -> %.4f, %d evaluations\n", tau, c,
              cu, r->initial_validation_error, r->final_validation_error, r->evaluations);
  for (const CandidateScore& s : r->steps[0].candidates) {
    std::printf("  %-20s %.3f %s\n", s.effect.c_str(), s.explained, s.verdict.c_str());
  }
  EXPECT_NEAR(tau, kTau, 0.05 * kTau);
  EXPECT_NEAR(c, 2000.0, 0.05 * 2000.0);
  EXPECT_NEAR(cu, 3000.0, 0.05 * 3000.0);
}

TEST(InputLagTest, ALagInputThatNoInputFeedsIsRefusedNamingTheField) {
  IdentificationProblem p;
  p.model = {"component_test", {}, {}};
  Record r;
  r.name = "rig";
  for (int k = 0; k < 64; ++k) {
    r.time.push_back(k / kRate);
    r.columns["d"].push_back(0.001 * std::sin(k * 0.3));
    r.columns["f"].push_back(std::sin(k * 0.3 + 0.2));
  }
  p.records = {r};
  p.inputs = {{"d", "displacement"}};
  p.outputs = {{"f", "force"}};
  p.parameters = {{"c", {}, 0.0, 8000.0, 3000.0}};
  p.fit = {"rig", 0.0, 0.2};
  p.validation = {"rig", 0.2, 0.0};
  p.sites.lag_input = "command";
  const absl::Status s = ValidateProblem(p);
  EXPECT_TRUE(absl::IsInvalidArgument(s)) << s;
  EXPECT_NE(s.message().find("sites.lag_input: 'command' is not the target of any input"),
            std::string::npos)
      << s.message();
}

}  // namespace
}  // namespace sprung::coordinator::identification
