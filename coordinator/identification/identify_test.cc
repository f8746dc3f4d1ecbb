// The loop on synthetic records whose truth carries an effect the nominal model lacks: it must
// name the effect, at least halve the validation error and recover the truth within 5 %; a
// record without a hidden effect must come back unchanged.
#include "coordinator/identification/identify.h"

#include <cmath>

#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/io/result_json.h"
#include "coordinator/identification/testing/quarter_car.h"
#include "coordinator/identification/testing/synthetic.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification {
namespace {

constexpr double kRate = 100.0;

using testing::Value;

// The step table on stdout: the figures docs/identification.md quotes.
void PrintSteps(const IdentificationResult& r) {
  std::printf("evaluations %d\n", r.evaluations);
  for (const Step& s : r.steps) {
    std::printf("step %d %-20s lm %d fit %.4f val %.4f bic %.1f\n", s.index, s.effect.c_str(),
                s.fit.lm_iterations, s.fit.fit_error, s.fit.validation_error, s.fit.bic);
    for (const ParameterEstimate& e : s.fit.parameters) {
      std::printf("   %-28s %.6g +- %.3g\n", e.name.c_str(), e.value, e.std_error);
    }
    for (const CandidateScore& c : s.candidates) {
      std::printf("   cand %-20s explained %.3f %s\n", c.effect.c_str(), c.explained,
                  c.verdict.c_str());
    }
  }
}

// The quarter car whose truth has a progressive compression bump stop 12 mm from the ride
// position (or none).
IdentificationProblem QuarterCarProblem(bool hidden_stop) {
  if (!hidden_stop) return testing::QuarterCarProblem({});
  return testing::QuarterCarProblem(
      {{"bump_stop", "stop",
        {{"gap_compression", 0.012}, {"gap_rebound", 10.0}, {"k", 4.0e7}, {"exponent", 2.0}}}});
}

TEST(IdentifyTest, FindsTheHiddenBumpStopOfAQuarterCarAndRecoversTheTruth) {
  InProcessEvaluator evaluator(2);
  absl::StatusOr<IdentificationResult> r = Identify(QuarterCarProblem(true), evaluator);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_FALSE(r->effects.empty());
  EXPECT_EQ(r->effects[0], "bump_stop");
  EXPECT_LT(r->final_validation_error, 0.5 * r->initial_validation_error);
  const Step& last = r->steps.back();
  EXPECT_NEAR(Value(last, "ks"), 29300.0, 0.05 * 29300.0);
  EXPECT_NEAR(Value(last, "cs"), 3000.0, 0.05 * 3000.0);
  EXPECT_NEAR(Value(last, "bump_stop.gap"), 0.012, 0.05 * 0.012);
  EXPECT_NEAR(Value(last, "bump_stop.exponent"), 2.0, 0.05 * 2.0);
  // The library fits the force at its reference overlap delta_ref; the truth's k (N/m^2)
  // gives the force there as k delta_ref^2.
  double delta_ref = 0.0;
  for (const sim::ConnectionSpec& c : last.model.connections) {
    for (const sim::ElementSpec& e : c.elements) {
      if (e.name == "bump_stop_suspension") delta_ref = e.parameters.at("delta_ref");
    }
  }
  ASSERT_GT(delta_ref, 0.0);
  const double f_ref = 4.0e7 * delta_ref * delta_ref;
  EXPECT_NEAR(Value(last, "bump_stop.f_ref"), f_ref, 0.05 * f_ref);
  std::printf("delta_ref %g f_ref truth %g\n", delta_ref, f_ref);
  PrintSteps(*r);
}


// A record without a hidden effect: every candidate only fits noise, so none may be added.
TEST(IdentifyTest, AddsNothingToAControlRecordWithoutAHiddenEffect) {
  InProcessEvaluator evaluator(2);
  absl::StatusOr<IdentificationResult> r = Identify(QuarterCarProblem(false), evaluator);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_TRUE(r->effects.empty()) << r->effects[0];
  ASSERT_EQ(r->steps.size(), 1u);
  EXPECT_NEAR(Value(r->steps[0], "ks"), 29300.0, 0.05 * 29300.0);
  EXPECT_NEAR(Value(r->steps[0], "cs"), 3000.0, 0.05 * 3000.0);
  // Every candidate was refused, and the JSON says so under its stable keys.
  const nlohmann::json j = ResultToJson(*r);
  EXPECT_TRUE(j["effects"].empty());
  EXPECT_EQ(j["steps"][0]["parameters"][0]["name"], "ks");
  for (const nlohmann::json& c : j["steps"][0]["candidates"]) {
    EXPECT_FALSE(c["accepted"].get<bool>()) << c["effect"];
    EXPECT_FALSE(c["verdict"].get<std::string>().empty());
  }
  EXPECT_EQ(j["steps"][0]["model"]["topology"], "quarter_car");
}

// The cab of Zhao et al.'s cab suspension identification (docs/references.md, 001) on four
// mounts driven by the frame; the truth mounts carry dry friction the linear model lacks, which
// biases the identified damping high (as the paper's bench fit did).
TEST(IdentifyTest, FindsDryFrictionInTheCabMountsAndTheDampingDropsBack) {
  const char* mounts[4] = {"fl", "fr", "rl", "rr"};
  sim::ModelSpec truth{"cab_3dof", {}, {}};
  std::vector<std::pair<std::string, std::vector<double>>> inputs;
  const int n = static_cast<int>(3 * kRate);
  for (int i = 0; i < 4; ++i) {
    const std::string m = mounts[i];
    truth.parameters["k_" + m] = 23500.0;
    truth.parameters["c_" + m] = 1400.0;
    truth.connections.push_back({m, false, {{"smooth_coulomb", "friction_" + m,
                                             {{"force", 60.0}, {"v_eps", 0.01}}}}});
    inputs.push_back({m, BandLimitedNoise(n, kRate, 0.8, 15.0, 0.004, 11 + i)});
  }
  SyntheticOptions options;
  options.sample_rate = kRate;
  options.noise = 0.01;
  absl::StatusOr<Record> record = SimulateRecord(
      truth, inputs, {"bounce_acc", "pitch_acc", "roll_acc"}, options, "bench");
  ASSERT_TRUE(record.ok()) << record.status();
  IdentificationProblem p;
  p.name = "cab";
  p.model = {"cab_3dof", {}, {}};
  p.records = {*record};
  std::vector<std::string> k_targets, c_targets;
  for (const char* m : mounts) {
    p.inputs.push_back({m, m});
    k_targets.push_back(std::string("k_") + m);
    c_targets.push_back(std::string("c_") + m);
    p.sites.connections.push_back(m);
  }
  p.outputs = {{"bounce_acc", "bounce_acc"}, {"pitch_acc", "pitch_acc"}, {"roll_acc", "roll_acc"}};
  p.parameters = {{"k", k_targets, 10000.0, 50000.0, 20000.0},
                  {"c", c_targets, 200.0, 6000.0, 1000.0}};
  p.fit = {"bench", 0.0, 2.0};
  p.validation = {"bench", 2.0, 0.0};
  p.sites.deflection_output = "fl_travel";
  p.sites.force_output = "fl_force";
  p.sites.friction_velocity = 0.01;
  p.sites.damping_parameter = "c";
  p.budget.generations = 2;
  p.budget.islands = 2;
  InProcessEvaluator evaluator(2);
  absl::StatusOr<IdentificationResult> r = Identify(p, evaluator);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_FALSE(r->effects.empty());
  EXPECT_EQ(r->effects[0], "coulomb_friction");
  EXPECT_LT(r->final_validation_error, 0.5 * r->initial_validation_error);
  EXPECT_GT(Value(r->steps[0], "c"), 1.05 * 1400.0);  // the linear fit absorbs friction
  const Step& last = r->steps.back();
  EXPECT_NEAR(Value(last, "k"), 23500.0, 0.05 * 23500.0);
  EXPECT_NEAR(Value(last, "c"), 1400.0, 0.05 * 1400.0);
  EXPECT_NEAR(Value(last, "coulomb_friction.force"), 60.0, 0.05 * 60.0);
  PrintSteps(*r);
}

}  // namespace
}  // namespace sprung::coordinator::identification
