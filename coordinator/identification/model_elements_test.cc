// The pieces the library adds to the sim layer: the component_test rig and the new elements,
// against their closed forms.
#include <cmath>

#include "gtest/gtest.h"
#include "worker/sim/elements/bump_stop.h"
#include "worker/sim/elements/identification_elements.h"
#include "worker/sim/elements/travel_elements.h"
#include "worker/sim/evaluate.h"

namespace sprung::coordinator::identification {
namespace {

// Imposed sine displacement and a constant command of 2: the rig's force must equal
// f0 + k x + c v + 2 F tanh(v / v_eps) sample by sample, with x and v the rig's own outputs.
TEST(ComponentTestModelTest, ForceIsOffsetPlusAssemblyPlusCommandTimesScaled) {
  sim::EvaluateInput input;
  input.model = {"component_test",
                 {{"scaled", false, {{"smooth_coulomb", "yield", {{"force", 300.0}, {"v_eps", 0.01}}}}}},
                 {{"k", 5000.0}, {"c", 2000.0}, {"f0", -40.0}}};
  sim::ScenarioSpec s;
  s.name = "rig";
  s.sample_rate = 200.0;
  s.duration = 1.0;
  s.excitation = {"step", {{"height", 0.0}}, "", {}, {}};
  sim::ExcitationSpec d{"series", {}, "", {}, {}}, u{"series", {}, "", {}, {}};
  for (int k = 0; k <= 400; ++k) {
    d.time.push_back(k / 400.0);
    d.values.push_back(0.01 * std::sin(2 * M_PI * 3.0 * k / 400.0));
    u.time.push_back(k / 400.0);
    u.values.push_back(2.0);
  }
  s.channels = {{"displacement", d}, {"command", u}};
  input.scenarios = {s};
  for (const char* o : {"force", "displacement", "velocity", "command"}) input.series.push_back({"rig", o});
  absl::StatusOr<std::unique_ptr<sim::PreparedRequest>> p = sim::Prepare(input);
  ASSERT_TRUE(p.ok()) << p.status();
  const sim::CandidateResult r = (*p)->Evaluate({"c", {}});
  ASSERT_EQ(r.status, sim::EvaluationStatus::kOk) << r.message;
  const std::vector<double>& f = r.series[0].values;
  const std::vector<double>& x = r.series[1].values;
  const std::vector<double>& v = r.series[2].values;
  ASSERT_EQ(f.size(), 200u);
  for (std::size_t k = 0; k < f.size(); ++k) {
    EXPECT_DOUBLE_EQ(r.series[3].values[k], 2.0);
    EXPECT_NEAR(x[k], 0.01 * std::sin(2 * M_PI * 3.0 * k / 200.0), 1e-12);
    const double expected = -40.0 + 5000.0 * x[k] + 2000.0 * v[k] + 2.0 * 300.0 * std::tanh(v[k] / 0.01);
    EXPECT_NEAR(f[k], expected, 1e-9 * 1000) << k;
  }
}

TEST(IdentificationElementsTest, MatchTheirClosedForms) {
  const sim::AsymmetricDamper asym(100.0, 1e-4);
  EXPECT_NEAR(asym.Force(0.0, 0.5, nullptr), 50.0, 1e-9);   // d |v|, rebound
  EXPECT_NEAR(asym.Force(0.0, -0.5, nullptr), 50.0, 1e-9);  // and compression alike
  const sim::PowerDamper power(400.0, 0.5, 1e-3);
  EXPECT_NEAR(power.Force(0.0, 0.25, nullptr), 200.0, 1e-9);
  EXPECT_NEAR(power.Force(0.0, -0.25, nullptr), -200.0, 1e-9);
  // reference_stop is bump_stop with k = f_ref / delta_ref^p.
  const double gap = 0.01, f_ref = 2500.0, delta = 0.02, p = 2.3;
  const sim::ReferenceStop ref(gap, f_ref, delta, p);
  const sim::BumpStop stop(gap, 10.0, f_ref / std::pow(delta, p), p);
  for (double x : {-0.005, -0.011, -0.02, -0.05}) {
    EXPECT_NEAR(ref.Force(x, 0.0, nullptr), stop.Force(x, 0.0, nullptr),
                1e-9 * std::abs(stop.Force(x, 0.0, nullptr)) + 1e-12);
  }
  EXPECT_NEAR(ref.Force(-gap - delta, 0.0, nullptr), -f_ref, 1e-9);
}

// The stops, play, knee and gas spring against the laws they stand for.
TEST(TravelElementsTest, MatchTheirClosedForms) {
  // The rebound stop mirrors the compression stop; both sides together are the two of them.
  const sim::ReferenceStop compression(0.01, 2500.0, 0.02, 2.3);
  const sim::ReboundStop rebound(0.015, 900.0, 0.02, 1.7);
  const sim::TravelStops both({0.01, 2500.0, 2.3}, {0.015, 900.0, 1.7}, 0.02);
  const sim::ReboundStop mirror(0.01, 2500.0, 0.02, 2.3);
  for (double x : {-0.05, -0.02, -0.011, -0.005, 0.0, 0.01, 0.016, 0.03, 0.06}) {
    EXPECT_NEAR(mirror.Force(-x, 0.0, nullptr), -compression.Force(x, 0.0, nullptr), 1e-9) << x;
    EXPECT_NEAR(both.Force(x, 0.0, nullptr),
                compression.Force(x, 0.0, nullptr) + rebound.Force(x, 0.0, nullptr), 1e-9)
        << x;
  }
  EXPECT_NEAR(rebound.Force(0.035, 0.0, nullptr), 900.0, 1e-9);  // f_ref at the reference overlap
  // A 20 kN/m spring with 2 mm of play each way: nothing inside, k (|x| - b) outside.
  const sim::FreePlay play(20000.0, 0.002);
  for (double x : {-0.01, -0.002, -0.001, 0.0, 0.0015, 0.004}) {
    const double dead = std::abs(x) <= 0.002 ? 0.0 : std::copysign(std::abs(x) - 0.002, x);
    EXPECT_NEAR(20000.0 * x + play.Force(x, 0.0, nullptr), 20000.0 * dead, 1e-9) << x;
  }
  // A 1000 N s/m damper with 3000 N s/m more below a 0.1 m/s knee: slope 4000, then 1000.
  const sim::VelocityKnee knee(3000.0, 0.1);
  EXPECT_NEAR(1000.0 * 0.05 + knee.Force(0.0, 0.05, nullptr), 200.0, 1e-9);
  EXPECT_NEAR(1000.0 * 0.3 + knee.Force(0.0, 0.3, nullptr), 400.0 + 200.0, 1e-9);
  EXPECT_NEAR(1000.0 * -0.3 + knee.Force(0.0, -0.3, nullptr), -600.0, 1e-9);
  // Air at 3 bar absolute under 0.01 m^2, a 0.2 m column, adiabatic: the pressure change times
  // the area, p (h / (h + x))^kappa - p, and the rate kappa p A / h.
  const double p = 3.0e5, area = 0.01, h = 0.2, kappa = 1.4, k = kappa * p * area / h;
  const sim::PolytropicSpring gas(k, h, kappa, true);
  const sim::PolytropicSpring excess(k, h, kappa, false);
  for (double x : {-0.08, -0.02, 0.0, 0.03, 0.1}) {
    const double f = -(p * std::pow(h / (h + x), kappa) - p) * area;
    EXPECT_NEAR(gas.Force(x, 0.0, nullptr), f, 1e-9 * std::abs(f) + 1e-9) << x;
    EXPECT_NEAR(excess.Force(x, 0.0, nullptr), f - k * x, 1e-9 * std::abs(f) + 1e-9) << x;
  }
  // Near zero the excess is the law's quadratic term -(kappa + 1) k x^2 / (2 h).
  const double x = 1e-4;
  EXPECT_NEAR(excess.Force(x, 0.0, nullptr), -(kappa + 1) * k * x * x / (2 * h),
              1e-3 * (kappa + 1) * k * x * x / (2 * h));
  EXPECT_DOUBLE_EQ(gas.Linearise().stiffness, k);
  EXPECT_DOUBLE_EQ(excess.Linearise().stiffness, 0.0);
}

}  // namespace
}  // namespace sprung::coordinator::identification
