// cab_3dof (ref. 001): modes against an independent 3x3 eigenproblem, symmetry of the bounce
// response, static start and the catalogue entry.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "Eigen/Dense"
#include "gtest/gtest.h"
#include "worker/sim/catalogue.h"
#include "worker/sim/evaluate.h"
#include "worker/sim/modal.h"

namespace sprung::sim {
namespace {

ModelSpec Cab(std::map<std::string, double> parameters = {}) {
  ModelSpec spec;
  spec.topology = "cab_3dof";
  spec.parameters = std::move(parameters);
  return spec;
}

TEST(Cab3Dof, ModalFrequenciesAreTheEigenvaluesOfMInverseKBuiltFromSeed001Equations) {
  // Unequal stiffnesses and an asymmetric geometry so that all three DOFs couple.
  const double m = 865, icx = 816, icy = 778, lc1 = 0.7, lc2 = 0.9;
  const double lat[4] = {0.55, 0.6, 0.5, 0.45};      // fl, fr, rl, rr
  const double k[4] = {25115, 25114, 25614, 25507};  // ref. 001 identified means
  absl::StatusOr<ModalResult> r = ModalAnalysis(Cab({{"lcfr", lat[1]},
                                                     {"lcrr", lat[3]},
                                                     {"k_fl", k[0]},
                                                     {"k_fr", k[1]},
                                                     {"k_rl", k[2]},
                                                     {"k_rr", k[3]}}));
  ASSERT_TRUE(r.ok()) << r.status();
  // dz_i / d(z, theta, phi) by ref. 001 eqs. 1-4.
  const double a[4][3] = {
      {1, -lc1, lat[0]}, {1, -lc1, -lat[1]}, {1, lc2, lat[2]}, {1, lc2, -lat[3]}};
  Eigen::Matrix3d kk = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 4; ++i) {
    for (int p = 0; p < 3; ++p) {
      for (int q = 0; q < 3; ++q) kk(p, q) += k[i] * a[i][p] * a[i][q];
    }
  }
  const Eigen::Vector3d mass(m, icy, icx);
  const Eigen::Matrix3d a_matrix = mass.cwiseInverse().asDiagonal() * kk;
  Eigen::EigenSolver<Eigen::Matrix3d> solver(a_matrix);
  std::vector<double> expected;
  for (int i = 0; i < 3; ++i) expected.push_back(std::sqrt(solver.eigenvalues()(i).real()));
  std::sort(expected.begin(), expected.end());
  ASSERT_EQ(r->modes.size(), 3u);
  EXPECT_EQ(r->dofs, (std::vector<std::string>{"cab.z", "cab.pitch", "cab.roll"}));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r->modes[i].undamped_rad_s, expected[i], 1e-9 * expected[i]) << i;
  }
}

TEST(Cab3Dof, DefaultRollModeIsDecoupledAtTheRootOfRollStiffnessOverIcxNear0Point9Hertz) {
  // Left-right symmetric defaults: roll separates, with K_roll = sum k_i lat_i^2.
  absl::StatusOr<ModalResult> r = ModalAnalysis(Cab());
  ASSERT_TRUE(r.ok()) << r.status();
  const double k_roll = 23500.0 * (2 * 0.55 * 0.55 + 2 * 0.5 * 0.5);
  const double roll_hz = std::sqrt(k_roll / 816.0) / (2 * std::numbers::pi);
  ASSERT_EQ(r->modes.size(), 3u);
  EXPECT_NEAR(r->modes[0].undamped_hz, roll_hz, 1e-9 * roll_hz);  // 0.898 Hz
  EXPECT_DOUBLE_EQ(r->modes[0].shape[2], 1.0);
  EXPECT_NEAR(r->modes[0].shape[0], 0.0, 1e-12);
  EXPECT_NEAR(r->modes[0].shape[1], 0.0, 1e-12);
  // Bounce and pitch couple (lc1 != lc2) into two modes between 1 and 2 Hz, all damped.
  EXPECT_GT(r->modes[1].undamped_hz, 1.0);
  EXPECT_LT(r->modes[2].undamped_hz, 2.0);
  for (const Mode& mode : r->modes) EXPECT_GT(mode.damping_ratio, 0.05);
}

// Equal sine on all four channels, recording bounce, pitch and roll.
EvaluateInput BounceInput(std::map<std::string, double> parameters) {
  EvaluateInput in;
  in.model = Cab(std::move(parameters));
  ScenarioSpec s;
  s.name = "bounce";
  s.duration = 4.0;
  s.sample_rate = 200.0;
  s.excitation.type = "sine";
  s.excitation.parameters = {{"amplitude", 0.01}, {"frequency", 1.5}};
  in.scenarios.push_back(s);
  for (const char* out : {"bounce_disp", "pitch_angle", "roll_angle", "seat_acc"}) {
    MetricSpec metric;
    metric.output = out;
    metric.kind = "max_abs";
    in.metrics.push_back(metric);
  }
  return in;
}

TEST(Cab3Dof, EqualInputsAtFourMountsOfASymmetricCabGiveBounceWithZeroPitchAndRoll) {
  // Left-right symmetric by default; lc1 = lc2 with equal mounts makes it fore-aft symmetric.
  auto prepared = Prepare(BounceInput(
      {{"lc1", 0.8}, {"lc2", 0.8}, {"c_fr", 1402.0}, {"c_rl", 1402.0}, {"c_rr", 1402.0}}));
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  CandidateResult r = (*prepared)->Evaluate({});
  ASSERT_EQ(r.status, EvaluationStatus::kOk) << r.message;
  EXPECT_GT(r.metrics.at("bounce/bounce_disp/max_abs"), 5e-3);
  EXPECT_LT(r.metrics.at("bounce/pitch_angle/max_abs"), 1e-15);
  EXPECT_LT(r.metrics.at("bounce/roll_angle/max_abs"), 1e-15);
}

TEST(Cab3Dof, EqualInputsWithTheDefaultLongerRearArmPitchTheCabButDoNotRollIt) {
  auto prepared = Prepare(BounceInput({{"c_fr", 1402.0}, {"c_rl", 1402.0}, {"c_rr", 1402.0}}));
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  CandidateResult r = (*prepared)->Evaluate({});
  ASSERT_EQ(r.status, EvaluationStatus::kOk) << r.message;
  EXPECT_GT(r.metrics.at("bounce/pitch_angle/max_abs"), 1e-4);
  EXPECT_LT(r.metrics.at("bounce/roll_angle/max_abs"), 1e-15);
}

TEST(Cab3Dof, StartsAtRestUntilAStepOnTheFrontLeftChannelArrivesAtHalfASecond) {
  EvaluateInput in;
  in.model = Cab();
  ScenarioSpec s;
  s.name = "step";
  s.duration = 1.0;
  s.sample_rate = 1000.0;
  for (const char* ch : {"fl", "fr", "rl", "rr"}) {
    s.channels[ch].type = "step";
    s.channels[ch].parameters = {{"height", std::string(ch) == "fl" ? 0.02 : 0.0}, {"time", 0.5}};
  }
  in.scenarios.push_back(s);
  in.series = {{"step", "seat_acc"}, {"step", "fl_travel"}, {"step", "rr_force"}};
  auto prepared = Prepare(in);
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  CandidateResult r = (*prepared)->Evaluate({});
  ASSERT_EQ(r.status, EvaluationStatus::kOk) << r.message;
  ASSERT_EQ(r.series.size(), 3u);
  for (const TimeSeries& series : r.series) {
    ASSERT_EQ(series.values.size(), 1000u);
    for (int i = 0; i < 500; ++i) EXPECT_EQ(series.values[i], 0.0) << series.output << " " << i;
    EXPECT_NE(series.values[999], 0.0) << series.output;
  }
  // The step pushes the frame up under the front-left mount: the mount compresses.
  EXPECT_LT(r.series[1].values[520], 0.0);
}

TEST(Cab3Dof, CatalogueListsItsSeed001ParametersUnitsRangesChannelsAndMounts) {
  const ModelInfo* cab = nullptr;
  for (const ModelInfo& m : GetCatalogue().models) {
    if (m.name == "cab_3dof") cab = &m;
  }
  ASSERT_NE(cab, nullptr);
  EXPECT_TRUE(cab->dynamic);
  EXPECT_EQ(cab->input_channels, (std::vector<std::string>{"fl", "fr", "rl", "rr"}));
  ASSERT_EQ(cab->connections.size(), 4u);
  EXPECT_EQ(cab->connections[0].default_elements,
            (std::vector<std::string>{"fl_spring:linear_spring", "fl_damper:linear_damper"}));
  std::map<std::string, const ParameterInfo*> by_name;
  for (const ParameterInfo& p : cab->parameters) by_name[p.name] = &p;
  EXPECT_EQ(by_name.at("m")->default_value, 865.0);
  EXPECT_EQ(by_name.at("m")->unit, "kg");
  EXPECT_EQ(by_name.at("Icx")->default_value, 816.0);
  EXPECT_EQ(by_name.at("Icy")->default_value, 778.0);
  EXPECT_EQ(by_name.at("Icy")->unit, "kg m^2");
  EXPECT_EQ(by_name.at("k_rr")->unit, "N/m");
  EXPECT_EQ(by_name.at("c_fl")->unit, "N s/m");
  EXPECT_GT(by_name.at("m")->min, 0.0);
  for (const ParameterInfo& p : cab->parameters) {
    EXPECT_LE(p.min, p.default_value) << p.name;
    EXPECT_GE(p.max, p.default_value) << p.name;
  }
  std::set<std::string> outputs;
  for (const OutputInfo& o : cab->outputs) outputs.insert(o.name);
  for (const char* o : {"seat_acc", "bounce_acc", "pitch_acc", "roll_acc", "fl_acc", "rr_acc",
                        "fl_travel", "rl_travel", "fr_force", "rr_force"}) {
    EXPECT_EQ(outputs.count(o), 1u) << o;
  }
}

}  // namespace
}  // namespace sprung::sim
