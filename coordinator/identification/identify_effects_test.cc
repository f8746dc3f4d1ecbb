// The loop across the library on a quarter car (a corner of the sports car of
// docs/references.md, 004, sweeps and TOPSIS: ks 29300 N/m, cs 3000 N s/m) whose truth carries
// one effect the nominal model lacks, 1 % measurement noise: each must be
// named, the validation error at least halved and the truth recovered within 5 %. The truths
// use other element types than the library where one exists (a digressive damper for the
// asymmetry, Berg friction), so the library's parametrisation is checked, not echoed.
#include <cmath>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/testing/quarter_car.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification {
namespace {

struct HiddenEffect {
  std::string label;
  sim::ElementSpec truth;               // added to the suspension connection
  std::string effect;                   // the library effect that must be named
  std::map<std::string, double> expect; // fitted parameter -> truth value
};

IdentificationResult IdentifyWithHidden(const HiddenEffect& h) {
  IdentificationProblem p = testing::QuarterCarProblem({h.truth});
  p.name = h.label;
  InProcessEvaluator evaluator(2);
  absl::StatusOr<IdentificationResult> r = Identify(p, evaluator);
  EXPECT_TRUE(r.ok()) << r.status();
  return r.ok() ? *r : IdentificationResult{};
}

// ctest names show the label, not the bytes of the struct.
void PrintTo(const HiddenEffect& h, std::ostream* os) { *os << h.label; }

class HiddenEffectTest : public ::testing::TestWithParam<HiddenEffect> {};

TEST_P(HiddenEffectTest, IsNamedHalvesTheValidationErrorAndRecoversTheTruthWithin5Percent) {
  const HiddenEffect& h = GetParam();
  const IdentificationResult r = IdentifyWithHidden(h);
  ASSERT_FALSE(r.steps.empty());
  ASSERT_EQ(r.effects, std::vector<std::string>{h.effect});
  EXPECT_LT(r.final_validation_error, 0.5 * r.initial_validation_error);
  const Step& last = r.steps.back();
  std::printf("%s: validation %.4f -> %.4f, %d evaluations\n", h.label.c_str(),
              r.initial_validation_error, r.final_validation_error, r.evaluations);
  for (const auto& [name, value] : h.expect) {
    bool found = false;
    for (const ParameterEstimate& e : last.fit.parameters) {
      if (e.name != name) continue;
      found = true;
      std::printf("  %-26s %.6g (truth %.6g, %+.2f %%)\n", name.c_str(), e.value, value,
                  100.0 * (e.value / value - 1.0));
      EXPECT_NEAR(e.value, value, 0.05 * std::abs(value)) << name;
    }
    EXPECT_TRUE(found) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    QuarterCar, HiddenEffectTest,
    ::testing::Values(
        // A hardening spring the linear fit absorbs into ks (+26 % there).
        HiddenEffect{"cubic",
                     {"polynomial_spring", "hidden", {{"k1", 0.0}, {"k2", 0.0}, {"k3", 1.0e7}}},
                     "cubic_stiffness",
                     {{"ks", 29300.0}, {"cs", 3000.0}, {"cubic_stiffness.k3", 1.0e7}}},
        // Rebound 1500, compression 300 N s/m on top of cs: symmetric part 900, asymmetry 600.
        HiddenEffect{"digressive",
                     {"digressive_damper",
                      "hidden",
                      {{"c_low_compression", 300.0},
                       {"c_high_compression", 300.0},
                       {"c_low_rebound", 1500.0},
                       {"c_high_rebound", 1500.0},
                       {"v_knee", 0.1}}},
                     "asymmetric_damping",
                     {{"ks", 29300.0}, {"cs", 3900.0}, {"asymmetric_damping.d", 600.0}}},
        HiddenEffect{"berg",
                     {"berg_friction", "hidden", {{"ffr_max", 200.0}, {"x_fr", 0.001}}},
                     "berg_friction",
                     {{"ks", 29300.0}, {"cs", 3000.0}, {"berg_friction.ffr_max", 200.0}}},
        // Degressive power-law damping, which friction imitates (n = 0.4 is near 0).
        HiddenEffect{"power_law",
                     {"power_damper", "hidden", {{"cp", 1500.0}, {"n", 0.4}, {"v_eps", 0.005}}},
                     "power_law_damping",
                     {{"ks", 29300.0},
                      {"cs", 3000.0},
                      {"power_law_damping.cp", 1500.0},
                      {"power_law_damping.n", 0.4}}}),
    [](const ::testing::TestParamInfo<HiddenEffect>& info) { return info.param.label; });

// A sensor chain that records the response 30 ms late (3 samples): the outputs of a clean
// truth shifted against the road. The loop must name the delay and measure it within 5 %.
TEST(HiddenDelayTest, ARecordingLagIsNamedAsTimeDelayAndMeasuredWithin5Percent) {
  IdentificationProblem p = testing::QuarterCarProblem({});
  constexpr int kLag = 3;  // samples at 100 Hz
  for (const char* output : {"body_acc", "susp_travel"}) {
    std::vector<double>& y = p.records[0].columns.at(output);
    std::vector<double> late(y.size(), 0.0);
    for (std::size_t k = kLag; k < y.size(); ++k) late[k] = y[k - kLag];
    y = late;
  }
  InProcessEvaluator evaluator(2);
  absl::StatusOr<IdentificationResult> r = Identify(p, evaluator);
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->effects, std::vector<std::string>{"time_delay"});
  EXPECT_LT(r->final_validation_error, 0.5 * r->initial_validation_error);
  double delay = NAN, ks = NAN, cs = NAN;
  for (const ParameterEstimate& e : r->steps.back().fit.parameters) {
    if (e.name == "time_delay.delay") delay = e.value;
    if (e.name == "ks") ks = e.value;
    if (e.name == "cs") cs = e.value;
  }
  std::printf("delay %.5f s, ks %.1f, cs %.1f; validation %.4f -> %.4f\n", delay, ks, cs,
              r->initial_validation_error, r->final_validation_error);
  EXPECT_NEAR(delay, 0.03, 0.05 * 0.03);
  EXPECT_NEAR(ks, 29300.0, 0.05 * 29300.0);
  EXPECT_NEAR(cs, 3000.0, 0.05 * 3000.0);
}

}  // namespace
}  // namespace sprung::coordinator::identification
