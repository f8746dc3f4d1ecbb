// cab_6dof (ref. 002): modes against the seed's, a run with all seven channels, symmetry and
// the catalogue entry.
#include <cmath>
#include <map>
#include <set>

#include "gtest/gtest.h"
#include "worker/sim/catalogue.h"
#include "worker/sim/elements/air_spring_damper_types.h"
#include "worker/sim/evaluate.h"
#include "worker/sim/modal.h"

namespace sprung::sim {
namespace {

ModelSpec Cab() {
  ModelSpec spec;
  spec.topology = "cab_6dof";
  return spec;
}

// The mode whose kinetic energy lies most in `dof` (shapes are undamped, so the energy share
// of DOF i is M_ii phi_i^2 over the total).
const Mode* DominatedBy(const ModalResult& r, int dof, const std::vector<double>& inertia) {
  const Mode* best = nullptr;
  double best_share = -1.0;
  for (const Mode& mode : r.modes) {
    double total = 0.0;
    for (size_t i = 0; i < inertia.size(); ++i) total += inertia[i] * mode.shape[i] * mode.shape[i];
    const double share = inertia[dof] * mode.shape[dof] * mode.shape[dof] / total;
    if (share > best_share) best_share = share, best = &mode;
  }
  return best;
}

TEST(Cab6Dof, RollPitchVerticalAndLateralModesLieWithin2PercentOfSeed002Table2) {
  absl::StatusOr<ModalResult> r = ModalAnalysis(Cab());
  ASSERT_TRUE(r.ok()) << r.status();
  ASSERT_EQ(r->dofs, (std::vector<std::string>{"cab.x", "cab.y", "cab.z", "cab.roll", "cab.pitch",
                                                "cab.yaw"}));
  ASSERT_EQ(r->modes.size(), 6u);
  const std::vector<double> inertia = {440, 440, 440, 400, 140, 260};  // the defaults
  struct Target {
    int dof;
    double hz;
  };
  // Ref. 002 Table 2: roll 0.973, pitch 1.316, vertical 2.181, lateral 7.827 Hz. The defaults
  // give 0.979, 1.317, 2.187, 7.868 Hz (docs/models.md).
  for (Target t : {Target{3, 0.973}, Target{4, 1.316}, Target{2, 2.181}, Target{1, 7.827}}) {
    const Mode* mode = DominatedBy(*r, t.dof, inertia);
    ASSERT_NE(mode, nullptr);
    EXPECT_NEAR(mode->undamped_hz, t.hz, 0.02 * t.hz) << r->dofs[t.dof];
  }
  // The three lowest modes are roll, pitch and vertical in that order, as in the seed.
  EXPECT_EQ(DominatedBy(*r, 3, inertia), &r->modes[0]);
  EXPECT_EQ(DominatedBy(*r, 4, inertia), &r->modes[1]);
  EXPECT_EQ(DominatedBy(*r, 2, inertia), &r->modes[2]);
}

// A scenario with its own excitation on every one of the seven channels.
ScenarioSpec AllChannels(double vertical_right, double lateral) {
  ScenarioSpec s;
  s.name = "frame";
  s.duration = 3.0;
  s.sample_rate = 500.0;
  auto sine = [](double amplitude, double hz, double phase) {
    ExcitationSpec e;
    e.type = "sine";
    e.parameters = {{"amplitude", amplitude}, {"frequency", hz}, {"phase", phase}};
    return e;
  };
  s.channels["fl"] = sine(0.005, 2.0, 0.0);
  s.channels["fr"] = sine(vertical_right, 2.0, 0.0);
  s.channels["rl"] = sine(0.005, 2.0, 0.5);
  s.channels["rr"] = sine(vertical_right, 2.0, 0.5);
  s.channels["lat_front"] = sine(lateral, 3.0, 0.0);
  s.channels["lat_rear"] = sine(lateral, 3.0, 0.2);
  s.channels["long"] = sine(0.0, 1.0, 0.0);
  return s;
}

EvaluateInput Request(ScenarioSpec scenario) {
  EvaluateInput in;
  in.model = Cab();
  in.scenarios.push_back(std::move(scenario));
  for (const char* out : {"seat_x_acc", "seat_y_acc", "seat_z_acc", "roll_angle", "pitch_angle",
                          "y_disp", "yaw_angle", "fl_travel", "rr_force"}) {
    MetricSpec m;
    m.output = out;
    m.kind = "max_abs";
    in.metrics.push_back(m);
  }
  return in;
}

TEST(Cab6Dof, RunsThroughPrepareAndEvaluateWithAnExcitationOnEachOfTheSevenChannels) {
  auto prepared = Prepare(Request(AllChannels(0.002, 0.001)));
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  CandidateResult r = (*prepared)->Evaluate({});
  ASSERT_EQ(r.status, EvaluationStatus::kOk) << r.message;
  for (const auto& [name, value] : r.metrics) {
    EXPECT_TRUE(std::isfinite(value)) << name;
    EXPECT_GT(value, 0.0) << name;
  }
  // 5 mm at 2 Hz under a cab on 2 Hz mounts: travel of millimetres to centimetres, not metres.
  EXPECT_LT(r.metrics.at("frame/fl_travel/max_abs"), 0.05);
}

TEST(Cab6Dof, EqualLeftAndRightVerticalInputsLeaveLateralRollAndYawAtZero) {
  auto prepared = Prepare(Request(AllChannels(0.005, 0.0)));
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  CandidateResult r = (*prepared)->Evaluate({});
  ASSERT_EQ(r.status, EvaluationStatus::kOk) << r.message;
  EXPECT_GT(r.metrics.at("frame/pitch_angle/max_abs"), 1e-4);
  EXPECT_GT(r.metrics.at("frame/seat_z_acc/max_abs"), 0.1);
  EXPECT_EQ(r.metrics.at("frame/roll_angle/max_abs"), 0.0);
  EXPECT_EQ(r.metrics.at("frame/y_disp/max_abs"), 0.0);
  EXPECT_EQ(r.metrics.at("frame/yaw_angle/max_abs"), 0.0);
  EXPECT_EQ(r.metrics.at("frame/seat_y_acc/max_abs"), 0.0);
}

TEST(Cab6Dof, ACommonRoadExcitationDrivesOnlyTheVerticalChannels) {
  // The road profile lifts the four rails; the lateral and longitudinal frame channels stay at
  // rest, so a symmetric cab neither sways nor surges.
  ScenarioSpec road;
  road.name = "frame";
  road.duration = 3.0;
  road.sample_rate = 500.0;
  road.speed = 10.0;
  road.excitation.type = "sine";
  road.excitation.parameters = {{"amplitude", 0.005}, {"wavelength", 5.0}};
  auto prepared = Prepare(Request(road));
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  CandidateResult r = (*prepared)->Evaluate({});
  ASSERT_EQ(r.status, EvaluationStatus::kOk) << r.message;
  EXPECT_GT(r.metrics.at("frame/seat_z_acc/max_abs"), 0.1);
  EXPECT_EQ(r.metrics.at("frame/y_disp/max_abs"), 0.0);
  EXPECT_EQ(r.metrics.at("frame/seat_y_acc/max_abs"), 0.0);
  EXPECT_EQ(r.metrics.at("frame/roll_angle/max_abs"), 0.0);
}

TEST(Cab6Dof, CatalogueListsTheSeed002AirUnitCoefficientsInSiWithUnitsAndRanges) {
  const ModelInfo* cab = nullptr;
  for (const ModelInfo& m : GetCatalogue().models) {
    if (m.name == "cab_6dof") cab = &m;
  }
  ASSERT_NE(cab, nullptr);
  EXPECT_EQ(cab->input_channels,
            (std::vector<std::string>{"fl", "fr", "rl", "rr", "lat_front", "lat_rear", "long"}));
  ASSERT_EQ(cab->connections.size(), 12u);
  EXPECT_EQ(
      cab->connections[0].default_elements,
      (std::vector<std::string>{"fl_spring:polynomial_spring", "fl_damper:power_law_damper"}));
  EXPECT_EQ(cab->connections[3].default_elements,
            (std::vector<std::string>{"rr_spring:piecewise_spring", "rr_damper:power_law_damper"}));
  std::map<std::string, const ParameterInfo*> p;
  for (const ParameterInfo& info : cab->parameters) {
    EXPECT_TRUE(p.emplace(info.name, &info).second) << "duplicate " << info.name;
    EXPECT_FALSE(info.unit.empty()) << info.name;
    EXPECT_LE(info.min, info.default_value) << info.name;
    EXPECT_GE(info.max, info.default_value) << info.name;
  }
  EXPECT_EQ(p.at("front_k1")->default_value, 2829.0);
  EXPECT_EQ(p.at("front_k3")->unit, "N/m^3");
  EXPECT_EQ(p.at("rear_k")->default_value, 33370.0);
  EXPECT_EQ(p.at("rear_a")->default_value, -0.020);
  EXPECT_EQ(p.at("rear_damper_c")->default_value, Seed002AirUnit::RearC());
  EXPECT_EQ(p.at("rear_damper_eta")->default_value, -4.269);
  EXPECT_EQ(p.at("front_damper_n")->default_value, 0.7453);
  EXPECT_EQ(p.at("front_damper_c")->unit, "N (s/m)^n");
  EXPECT_EQ(p.at("k_lat_front")->unit, "N/m");
  EXPECT_EQ(p.at("m")->default_value, 440.0);
  std::set<std::string> outputs;
  for (const OutputInfo& o : cab->outputs) outputs.insert(o.name);
  for (const char* o : {"seat_x_acc", "seat_y_acc", "seat_z_acc", "roll_angle", "pitch_angle",
                        "fl_travel", "rr_travel", "fl_force", "rl_lat_force", "fr_long_force"}) {
    EXPECT_EQ(outputs.count(o), 1u) << o;
  }
}

}  // namespace
}  // namespace sprung::sim
