// What the loop says is still missing, and the stepwise selection that keeps imitations out:
// the noise floor against the noise a synthetic record was given, a two-sided stop that a
// forward-only loop imitated with a cubic spring, and a force no library effect has
// (position-dependent damping F = c x v), which must be reported as remaining structure with
// where it acts.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/effects.h"
#include "coordinator/identification/elimination.h"
#include "coordinator/identification/fit.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/noise_floor.h"
#include "coordinator/identification/residual_structure.h"
#include "coordinator/identification/simulation.h"
#include "coordinator/identification/testing/quarter_car.h"
#include "coordinator/identification/testing/synthetic.h"
#include "gtest/gtest.h"
#include "worker/sim/elements/force_map.h"

namespace sprung::coordinator::identification {
namespace {

using testing::Value;

void PrintResult(const IdentificationResult& r) {
  for (const Step& s : r.steps) {
    std::printf("step %d %s%-20s val %.4f bic %.1f\n", s.index, s.removed ? "-" : "+",
                s.effect.c_str(), s.fit.validation_error, s.fit.bic);
    for (const ParameterEstimate& e : s.fit.parameters) {
      std::printf("   %-32s %.6g\n", e.name.c_str(), e.value);
    }
    for (const std::string& w : s.fit.warnings) std::printf("   warning: %s\n", w.c_str());
    for (const CandidateScore& c : s.candidates) {
      std::printf("   cand %-20s explained %.3f %s\n", c.effect.c_str(), c.explained,
                  c.verdict.c_str());
    }
  }
  std::printf("%s\n%d evaluations\n", r.structure.summary.c_str(), r.evaluations);
}

double Rms(const std::vector<double>& y, std::size_t begin, std::size_t end) {
  double s = 0.0;
  for (std::size_t k = begin; k < end; ++k) s += y[k] * y[k];
  return std::sqrt(s / static_cast<double>(end - begin));
}

double Variance(const std::vector<double>& y) {
  double m = 0.0, s = 0.0;
  for (double v : y) m += v;
  m /= static_cast<double>(y.size());
  for (double v : y) s += (v - m) * (v - m);
  return s / static_cast<double>(y.size());
}

// The true model's residual is the noise itself: the floor must find the sigma that was added
// (2 % of each output's RMS) and the validation error that noise alone gives.
TEST(NoiseFloorTest, TheTrueModelsResidualGivesTheNoiseThatWasAddedWithin8Percent) {
  constexpr double kRate = 100.0, kSeconds = 60.0, kNoise = 0.02;
  const sim::ModelSpec truth{"quarter_car", {}, {{"ks", 29300.0}, {"cs", 3000.0}}};
  const std::vector<double> road =
      BandLimitedNoise(static_cast<int>(kSeconds * kRate), kRate, 0.5, 15.0, 0.015, 7);
  SyntheticOptions noisy;
  noisy.sample_rate = kRate;
  noisy.noise = kNoise;
  SyntheticOptions clean = noisy;
  clean.noise = 0.0;
  const std::vector<std::string> outputs = {"body_acc", "susp_travel"};
  absl::StatusOr<Record> measured = SimulateRecord(truth, {{"road", road}}, outputs, noisy, "drive");
  absl::StatusOr<Record> exact = SimulateRecord(truth, {{"road", road}}, outputs, clean, "drive");
  ASSERT_TRUE(measured.ok() && exact.ok());
  IdentificationProblem p;
  p.name = "noise";
  p.model = {"quarter_car", {}, {}};
  p.records = {*measured};
  p.inputs = {{"road", "road"}};
  p.outputs = {{"body_acc", "body_acc"}, {"susp_travel", "susp_travel", 1.0, 0.0, 3.0}};
  p.parameters = {{"ks", {}, 10000.0, 60000.0, 29300.0}, {"cs", {}, 500.0, 8000.0, 3000.0}};
  p.fit = {"drive", 0.0, 40.0};
  p.validation = {"drive", 40.0, 0.0};
  absl::StatusOr<std::unique_ptr<Simulation>> sim = Simulation::Create(p, {p.model, p.parameters});
  ASSERT_TRUE(sim.ok()) << sim.status();
  InProcessEvaluator evaluator(2);
  absl::StatusOr<std::vector<PointResponse>> r =
      (*sim)->Run({Eigen::Vector2d(29300.0, 3000.0)}, evaluator, {}, true);
  ASSERT_TRUE(r.ok() && (*r)[0].ok);
  const NoiseFloor floor = EstimateNoiseFloor(p, **sim, (*r)[0]);
  ASSERT_TRUE(floor.estimated);
  const std::size_t n = road.size();
  double expected_sq = 0.0, weights = 0.0;
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    const double sigma = kNoise * Rms(exact->columns.at(outputs[o]), 0, n);
    std::printf("%s: noise rms %.5g, estimated %.5g (%+.1f %%)\n", outputs[o].c_str(), sigma,
                floor.rms[o], 100 * (floor.rms[o] / sigma - 1));
    EXPECT_NEAR(floor.rms[o], sigma, 0.08 * sigma) << outputs[o];
    const std::vector<double> validation(measured->columns.at(outputs[o]).begin() + 4000,
                                         measured->columns.at(outputs[o]).end());
    expected_sq += p.outputs[o].weight * sigma * sigma / Variance(validation);
    weights += p.outputs[o].weight;
  }
  const double expected = std::sqrt(expected_sq / weights);
  std::printf("floor %.5g, expected %.5g; validation error of the truth %.5g\n", floor.error,
              expected, (*r)[0].validation_error);
  EXPECT_NEAR(floor.error, expected, 0.08 * expected);
  // The true model's own validation error is that noise: the ratio is about one.
  EXPECT_NEAR((*r)[0].validation_error / floor.error, 1.0, 0.1);
}

// The case a forward-only loop got wrong, with the library it had then (a cubic spring and
// one-sided stops): stops at both ends of travel, 10 mm out. The cubic imitates both ends at
// once and no one-sided stop improves on it, so the loop may end there; the result must not
// pass that off: the step flags how far ks moved, and the remaining structure names both ends
// of travel.
TEST(RemainingStructureTest, ACubicImitatingTwoSidedStopsIsFlaggedAndTheEndsOfTravelReported) {
  IdentificationProblem p = testing::QuarterCarProblem(
      {{"bump_stop", "stops",
        {{"gap_compression", 0.010}, {"gap_rebound", 0.010}, {"k", 4.0e7}, {"exponent", 2.0}}}});
  p.sites.effects = {"cubic_stiffness", "bump_stop", "rebound_stop"};
  InProcessEvaluator evaluator(2);
  absl::StatusOr<IdentificationResult> r = Identify(p, evaluator);
  ASSERT_TRUE(r.ok()) << r.status();
  PrintResult(*r);
  if (r->effects == std::vector<std::string>{"cubic_stiffness"}) {
    bool flagged = false;
    for (const std::string& w : r->steps.back().fit.warnings) {
      flagged |= w.rfind("ks moved", 0) == 0;
    }
    EXPECT_TRUE(flagged);
    const RemainingStructure& s = r->structure;
    EXPECT_TRUE(s.remains) << s.summary;
    EXPECT_NE(s.where.find("beyond +"), std::string::npos) << s.where;
    EXPECT_NE(s.where.find("below -"), std::string::npos) << s.where;
    EXPECT_NE(s.where.find("of deflection"), std::string::npos) << s.where;
    EXPECT_LT(s.map_validation_error, 0.5 * s.validation_error);
  } else {
    // Found the stops after all: then the cubic must have gone and the truth come back.
    std::vector<std::string> effects = r->effects;
    std::sort(effects.begin(), effects.end());
    EXPECT_EQ(effects, (std::vector<std::string>{"bump_stop", "rebound_stop"}));
    EXPECT_NEAR(Value(r->steps.back(), "ks"), 29300.0, 0.05 * 29300.0);
  }
}

// Backward elimination on a model that carries an imitation: a quarter car with a hidden
// compression stop, fitted with a cubic spring and the stop. Refitted without the cubic, the
// model loses nothing, so the cubic goes, and the refit recovers the truth within 5 %; the
// stop, whose removal the data refuses, stays.
TEST(EliminationTest, TheCubicBesideTheTrueStopGoesAndTheStopStays) {
  IdentificationProblem p = testing::QuarterCarProblem(
      {{"bump_stop", "stop",
        {{"gap_compression", 0.012}, {"gap_rebound", 10.0}, {"k", 4.0e7}, {"exponent", 2.0}}}});
  MotionScales scales;
  scales.deflection_rms = 0.008;
  scales.deflection_max = scales.compression_max = scales.extension_max = 0.025;
  scales.velocity_rms = 0.15;
  scales.force_rms = 400.0;
  std::map<std::string, Effect> library;
  for (Effect& e : BuildLibrary(p.sites, scales, p.sites.damping_parameter)) library[e.name] = e;
  InProcessEvaluator evaluator(2);
  for (const bool cubic_first : {true, false}) {
    const std::vector<Effect> applied =
        cubic_first ? std::vector<Effect>{library.at("cubic_stiffness"), library.at("bump_stop")}
                    : std::vector<Effect>{library.at("bump_stop"), library.at("cubic_stiffness")};
    ModelUnderTest model{p.model, p.parameters};
    std::vector<double> values = {29300.0, 3000.0};
    for (const Effect& e : applied) {
      ApplyEffect(e, p.sites, p.sites.damping_parameter, &model.model, &model.parameters, &values);
    }
    absl::StatusOr<FitOutcome> fit =
        FitAll(p, model, Eigen::Map<Eigen::VectorXd>(values.data(), values.size()), false, 50,
               evaluator, {}, 1, "both");
    ASSERT_TRUE(fit.ok()) << fit.status();
    absl::StatusOr<Removal> removal = TryRemovals(p, applied, *fit, evaluator, {}, absl::OkStatus(), 2);
    ASSERT_TRUE(removal.ok()) << removal.status();
    std::printf("%s first: validation %.5f bic %.1f; removal %d\n", applied[0].name.c_str(),
                fit->summary.validation_error, fit->summary.bic, removal->which);
    if (cubic_first) {
      // Only the earlier effect is tried: the cubic, which must go.
      ASSERT_EQ(removal->which, 0);
      ASSERT_TRUE(removal->fit.has_value());
      std::printf("  without it: validation %.5f bic %.1f\n",
                  removal->fit->summary.validation_error, removal->fit->summary.bic);
      for (const ParameterEstimate& e : removal->fit->summary.parameters) {
        const std::map<std::string, double> truth = {
            {"ks", 29300.0}, {"cs", 3000.0}, {"bump_stop.gap", 0.012}};
        if (truth.count(e.name) > 0) {
          EXPECT_NEAR(e.value, truth.at(e.name), 0.05 * truth.at(e.name)) << e.name;
        }
        EXPECT_EQ(e.name.rfind("cubic_stiffness", 0), std::string::npos) << e.name;
      }
    } else {
      EXPECT_EQ(removal->which, -1);  // the stop is what the data needs
    }
  }
}

// With the whole library the two-sided stop is one effect, or both one-sided ones.
TEST(StepwiseTest, TwoSidedStopsAreNamedWithTheWholeLibrary) {
  IdentificationProblem p = testing::QuarterCarProblem(
      {{"bump_stop", "stops",
        {{"gap_compression", 0.010}, {"gap_rebound", 0.010}, {"k", 4.0e7}, {"exponent", 2.0}}}});
  InProcessEvaluator evaluator(2);
  absl::StatusOr<IdentificationResult> r = Identify(p, evaluator);
  ASSERT_TRUE(r.ok()) << r.status();
  PrintResult(*r);
  std::vector<std::string> effects = r->effects;
  std::sort(effects.begin(), effects.end());
  EXPECT_TRUE(effects == std::vector<std::string>{"travel_stops"} ||
              effects == (std::vector<std::string>{"bump_stop", "rebound_stop"}))
      << ::testing::PrintToString(effects);
  const Step& last = r->steps.back();
  EXPECT_NEAR(Value(last, "ks"), 29300.0, 0.05 * 29300.0);
  EXPECT_NEAR(Value(last, "cs"), 3000.0, 0.05 * 3000.0);
  EXPECT_LE(r->structure.ratio, 1.5) << r->structure.summary;
}

// Position-dependent damping F = c x v (damping growing in extension, falling in compression;
// x v is bilinear, so a force_map truth spanning the travel is exactly that law). No library
// effect has it: the result must say that structure remains, that a force at the site
// explains most of it, and that it depends on deflection and rate together.
TEST(RemainingStructureTest, AForceNoEffectHasIsReportedWithWhereItActs) {
  constexpr double kC = 1.2e5;  // N s/m per m of deflection
  sim::ElementSpec truth{"force_map", "xv", {{"x_min", -0.1}, {"x_max", 0.1}, {"v_min", -2.0}, {"v_max", 2.0}}};
  for (int i = 0; i < sim::ForceMap::kDeflectionNodes; ++i) {
    for (int j = 0; j < sim::ForceMap::kRateNodes; ++j) {
      const double x = -0.1 + 0.2 * i / (sim::ForceMap::kDeflectionNodes - 1);
      const double v = -2.0 + 4.0 * j / (sim::ForceMap::kRateNodes - 1);
      truth.parameters[sim::ForceMap::NodeRole(i, j)] = kC * x * v;
    }
  }
  IdentificationProblem p = testing::QuarterCarProblem({truth});
  InProcessEvaluator evaluator(2);
  absl::StatusOr<IdentificationResult> r = Identify(p, evaluator);
  ASSERT_TRUE(r.ok()) << r.status();
  PrintResult(*r);
  const RemainingStructure& s = r->structure;
  ASSERT_TRUE(s.noise.estimated);
  EXPECT_TRUE(s.remains) << s.summary;
  ASSERT_TRUE(s.mapped) << s.summary;
  std::printf("map: validation %.4f -> %.4f; %s\n", s.validation_error, s.map_validation_error,
              s.where.c_str());
  EXPECT_LT(s.map_validation_error, 0.5 * s.validation_error);
  EXPECT_NE(s.where.find("deflection and rate together"), std::string::npos) << s.where;
  EXPECT_NE(s.summary.find("structure remains"), std::string::npos) << s.summary;
}

// The words of the map: a force only beyond +-11 mm reads as both ends of travel.
TEST(RemainingStructureTest, DescribeWhereNamesBothEndsOfTravel) {
  ResidualForceMap map;
  for (int i = 0; i < sim::ForceMap::kDeflectionNodes; ++i) {
    map.deflection.push_back(-0.02 + 0.005 * i);  // -20 .. +20 mm
  }
  for (int j = 0; j < sim::ForceMap::kRateNodes; ++j) map.rate.push_back(-0.3 + 0.1 * j);
  map.force.assign(map.deflection.size(), std::vector<double>(map.rate.size(), 0.0));
  map.samples.assign(map.deflection.size(), std::vector<double>(map.rate.size(), 10.0));
  for (std::size_t i = 0; i < map.deflection.size(); ++i) {
    const double x = map.deflection[i];
    const double f = std::abs(x) > 0.011 ? std::copysign(1e6 * (std::abs(x) - 0.011), x) : 0.0;
    map.by_deflection.push_back(f);
    for (double& cell : map.force[i]) cell = f;
  }
  map.by_rate.assign(map.rate.size(), 0.0);
  const std::string where = DescribeWhere(map);
  EXPECT_NE(where.find("beyond +"), std::string::npos) << where;
  EXPECT_NE(where.find("below -"), std::string::npos) << where;
  EXPECT_NE(where.find("of deflection"), std::string::npos) << where;
  EXPECT_EQ(where.find("of rate"), std::string::npos) << where;
  std::printf("%s\n", where.c_str());
}

}  // namespace
}  // namespace sprung::coordinator::identification
