// The cab models against what is known exactly: static equilibrium under gravity and free
// decay. Both models are written about the static ride position (gravity and preload balance
// there; docs/models.md), so gravity is applied as the equivalent frame motion: a frame that
// accelerates upwards at g loads the cab, relative to the frame, exactly as gravity does. Once
// the transient has died out every mount's deflection is its share of the weight over its
// stiffness, the share following from the lever rule (left-right symmetric mounts, so the
// front and rear pairs carry m g l_rear / L and m g l_front / L whatever their stiffnesses).
// In free decay after a frame step the total mechanical energy (kinetic plus the springs'
// potential, computed here from the outputs and the documented kinematics) never grows.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "worker/sim/evaluate.h"

namespace sprung::sim {
namespace {

constexpr double kG = 9.80665;

// z(t) = g t^2 / 2 as a series excitation. A series' velocity is the slope of the segment
// holding t, g dt / 2 too high at a knot; knots on the solver's stage times would bias the
// dampers' mean input velocity by about g h / 6 and shift the static deflection by
// c g h / (6 k) (1e-4 of it here). So the knots are fine (73 us) and incommensurate with the
// solver's steps, and the slope error averages out.
ExcitationSpec ConstantUpwardAcceleration(double duration) {
  ExcitationSpec e;
  e.type = "series";
  constexpr double kKnot = 73e-6;
  for (int k = 0; k * kKnot <= duration + kKnot; ++k) {
    const double t = k * kKnot;
    e.time.push_back(t);
    e.values.push_back(0.5 * kG * t * t);
  }
  return e;
}

ExcitationSpec Step(double height, double time) {
  ExcitationSpec e;
  e.type = "step";
  e.parameters = {{"height", height}, {"time", time}};
  return e;
}

// Runs `in` (one scenario) and returns the recorded series by output name.
std::map<std::string, std::vector<double>> Simulate(EvaluateInput in,
                                               const std::vector<std::string>& outputs) {
  for (const std::string& o : outputs) in.series.push_back({in.scenarios[0].name, o});
  auto prepared = Prepare(in);
  EXPECT_TRUE(prepared.ok()) << prepared.status();
  if (!prepared.ok()) return {};
  CandidateResult r = (*prepared)->Evaluate({});
  EXPECT_EQ(r.status, EvaluationStatus::kOk) << r.message;
  std::map<std::string, std::vector<double>> out;
  for (TimeSeries& s : r.series) out[s.output] = std::move(s.values);
  return out;
}

// ---- cab_3dof (ref. 001)

const std::map<std::string, double> kCab3Dof = {
    {"m", 865.0},      {"Icx", 816.0},    {"Icy", 778.0},    {"lc1", 0.7},     {"lc2", 0.9},
    {"k_fl", 20000.0}, {"k_fr", 20000.0}, {"k_rl", 30000.0}, {"k_rr", 30000.0},
    // Heavier than the bench dampers so the transient dies out within the run.
    {"c_fl", 4000.0},  {"c_fr", 4000.0},  {"c_rl", 4000.0},  {"c_rr", 4000.0}};

EvaluateInput Cab3Dof(ScenarioSpec scenario) {
  EvaluateInput in;
  in.model.topology = "cab_3dof";
  in.model.parameters = kCab3Dof;
  in.scenarios.push_back(std::move(scenario));
  return in;
}

TEST(CabStatics, Cab3DofUnderGravitySettlesOnTheLeverRuleWeightShareOverEachMountsStiffness) {
  ScenarioSpec s;
  s.name = "gravity";
  s.duration = 10.0;
  s.sample_rate = 1000.0;
  for (const char* ch : {"fl", "fr", "rl", "rr"}) s.channels[ch] = ConstantUpwardAcceleration(10.0);
  auto out = Simulate(Cab3Dof(s), {"fl_travel", "fr_travel", "rl_travel", "rr_travel", "roll_angle",
                              "bounce_acc"});
  ASSERT_EQ(out.size(), 6u);
  const double m = kCab3Dof.at("m"), l1 = kCab3Dof.at("lc1"), l2 = kCab3Dof.at("lc2");
  // Compression (travel = cab - frame < 0) of each mount of a pair carrying its share.
  const double front = -m * kG * l2 / (l1 + l2) / 2.0 / kCab3Dof.at("k_fl");  // -0.1193 m
  const double rear = -m * kG * l1 / (l1 + l2) / 2.0 / kCab3Dof.at("k_rl");   // -0.0618 m
  for (const auto& [name, expected] : std::map<std::string, double>{
           {"fl_travel", front}, {"fr_travel", front}, {"rl_travel", rear}, {"rr_travel", rear}}) {
    EXPECT_NEAR(out[name].back() / expected, 1.0, 1e-4) << name << " " << out[name].back();
  }
  EXPECT_NEAR(out["roll_angle"].back(), 0.0, 1e-12);
  // And the cab moves with the frame: its acceleration is g.
  EXPECT_NEAR(out["bounce_acc"].back() / kG, 1.0, 1e-3);  // ripple of the series knots
}

// E = kinetic + sum of mount potentials for a linear cab_3dof in free decay.
TEST(CabEnergy, Cab3DofInFreeDecayAfterAFrameStepNeverGainsEnergy) {
  ScenarioSpec s;
  s.name = "decay";
  s.duration = 6.0;
  s.sample_rate = 1000.0;
  // Every channel steps at 0.2 s, by different heights: bounce, pitch and roll all move.
  s.channels["fl"] = Step(0.02, 0.2);
  s.channels["fr"] = Step(-0.01, 0.2);
  s.channels["rl"] = Step(0.005, 0.2);
  s.channels["rr"] = Step(0.0, 0.2);
  std::map<std::string, double> bench = kCab3Dof;
  for (const char* c : {"c_fl", "c_fr", "c_rl", "c_rr"}) bench[c] = 1400.0;  // ref. 001's
  EvaluateInput in = Cab3Dof(s);
  in.model.parameters = bench;
  const std::vector<std::string> names = {"bounce_vel", "pitch_rate", "roll_rate", "fl_travel",
                                          "fr_travel", "rl_travel", "rr_travel"};
  auto out = Simulate(in, names);
  ASSERT_EQ(out.size(), names.size());
  const std::vector<double> k = {bench["k_fl"], bench["k_fr"], bench["k_rl"], bench["k_rr"]};
  auto energy = [&](std::size_t i) {
    double e = 0.5 * bench["m"] * std::pow(out["bounce_vel"][i], 2) +
               0.5 * bench["Icy"] * std::pow(out["pitch_rate"][i], 2) +
               0.5 * bench["Icx"] * std::pow(out["roll_rate"][i], 2);
    for (int j = 0; j < 4; ++j) e += 0.5 * k[j] * std::pow(out[names[3 + j]][i], 2);
    return e;
  };
  const std::size_t start = 201;  // the first sample after the step
  const double e0 = energy(start);
  ASSERT_GT(e0, 1.0);  // J: the step put real energy in
  double worst_rise = 0.0;
  for (std::size_t i = start + 1; i < out["bounce_vel"].size(); ++i) {
    worst_rise = std::max(worst_rise, (energy(i) - energy(i - 1)) / e0);
  }
  EXPECT_LE(worst_rise, 1e-9) << "energy grew by " << worst_rise << " of E0 in one step";
  // The four steps warp the frame (three DOFs cannot follow four points), so some potential
  // energy stays in the mounts at rest; the motion itself dies out.
  const std::size_t last = out["bounce_vel"].size() - 1;
  EXPECT_LT(energy(last), 0.7 * e0);
  const double kinetic = 0.5 * bench["m"] * std::pow(out["bounce_vel"][last], 2) +
                         0.5 * bench["Icy"] * std::pow(out["pitch_rate"][last], 2) +
                         0.5 * bench["Icx"] * std::pow(out["roll_rate"][last], 2);
  EXPECT_LT(kinetic, 1e-4 * e0);
  RecordProperty("worst_relative_rise", std::to_string(worst_rise));
}

// ---- cab_6dof (ref. 002) on linear air units (the default laws are nonlinear; linear units
// make the weight share and the potential energy closed forms).

constexpr double kFrontK = 20000.0, kRearK = 30000.0, kUnitC = 3000.0;

EvaluateInput Cab6DofLinear(ScenarioSpec scenario) {
  EvaluateInput in;
  in.model.topology = "cab_6dof";
  for (const char* unit : {"fl", "fr", "rl", "rr"}) {
    ConnectionSpec c;
    c.name = unit;
    c.replace_defaults = true;
    const bool front = unit[0] == 'f';
    c.elements.push_back({"linear_spring", std::string(unit) + "_k", {{"k", front ? kFrontK : kRearK}}});
    c.elements.push_back({"linear_damper", std::string(unit) + "_c", {{"c", kUnitC}}});
    in.model.connections.push_back(c);
  }
  in.scenarios.push_back(std::move(scenario));
  return in;
}

// Default geometry and masses of cab_6dof (docs/models.md).
constexpr double kM = 440, kIxx = 400, kIyy = 140, kIzz = 260, kLf = 1.45, kLr = 0.35,
                 kYf = 0.45, kYr = 0.50, kH = 0.40;
constexpr double kKLat[2] = {240000, 370000}, kKLong[2] = {210000, 140000};

TEST(CabStatics, Cab6DofUnderGravitySettlesOnTheLeverRuleWeightShareOverEachUnitsStiffness) {
  ScenarioSpec s;
  s.name = "gravity";
  s.duration = 10.0;
  s.sample_rate = 1000.0;
  for (const char* ch : {"fl", "fr", "rl", "rr"}) s.channels[ch] = ConstantUpwardAcceleration(10.0);
  for (const char* ch : {"lat_front", "lat_rear", "long"}) s.channels[ch] = Step(0.0, 0.0);
  auto out = Simulate(Cab6DofLinear(s), {"fl_travel", "fr_travel", "rl_travel", "rr_travel",
                                    "fl_long_force", "rr_lat_force", "y_disp", "roll_angle"});
  ASSERT_EQ(out.size(), 8u);
  // The bushings are horizontal and carry no weight: x shifts until their forces vanish.
  const double front = -kM * kG * kLr / (kLf + kLr) / 2.0 / kFrontK;  // -0.0210 m
  const double rear = -kM * kG * kLf / (kLf + kLr) / 2.0 / kRearK;    // -0.0579 m
  for (const auto& [name, expected] : std::map<std::string, double>{
           {"fl_travel", front}, {"fr_travel", front}, {"rl_travel", rear}, {"rr_travel", rear}}) {
    EXPECT_NEAR(out[name].back() / expected, 1.0, 1e-4) << name << " " << out[name].back();
  }
  EXPECT_NEAR(out["fl_long_force"].back(), 0.0, 1e-2);  // N, against a weight of 4315 N
  // N: zero by symmetry, to rounding (2e-12 of the weight; exact steps' balanced exponential).
  EXPECT_NEAR(out["rr_lat_force"].back(), 0.0, 1e-8);
  EXPECT_NEAR(out["y_disp"].back(), 0.0, 1e-12);
  EXPECT_NEAR(out["roll_angle"].back(), 0.0, 1e-12);
}

TEST(CabEnergy, Cab6DofInFreeDecayAfterAFrameStepNeverGainsEnergy) {
  // 10 kHz output so that central differences of the displacements give the velocities to
  // about 1e-6 of the kinetic energy.
  const double fs = 10000.0;
  ScenarioSpec s;
  s.name = "decay";
  s.duration = 3.0;
  s.sample_rate = fs;
  s.channels["fl"] = Step(0.02, 0.1);
  s.channels["fr"] = Step(0.0, 0.1);
  s.channels["rl"] = Step(-0.01, 0.1);
  s.channels["rr"] = Step(0.005, 0.1);
  for (const char* ch : {"lat_front", "lat_rear", "long"}) s.channels[ch] = Step(0.0, 0.0);
  const std::vector<std::string> dofs = {"x_disp",     "y_disp",      "z_disp",
                                         "roll_angle", "pitch_angle", "yaw_angle"};
  std::vector<std::string> names = dofs;
  for (const char* t : {"fl_travel", "fr_travel", "rl_travel", "rr_travel"}) names.push_back(t);
  auto out = Simulate(Cab6DofLinear(s), names);
  ASSERT_EQ(out.size(), names.size());
  const double inertia[6] = {kM, kM, kM, kIxx, kIyy, kIzz};
  // Mount points (ahead, left, up) and bushing deflections from docs/models.md's kinematics
  // (the lateral and longitudinal frame channels stay at zero).
  const double ahead[4] = {kLf, kLf, -kLr, -kLr}, left[4] = {kYf, -kYf, kYr, -kYr}, up = -kH;
  auto q = [&](int dof, std::size_t i) { return out[dofs[dof]][i]; };
  auto energy = [&](std::size_t i) {
    double e = 0.0;
    for (int d = 0; d < 6; ++d) {
      const double v = (q(d, i + 1) - q(d, i - 1)) * fs / 2.0;
      e += 0.5 * inertia[d] * v * v;
    }
    for (int m = 0; m < 4; ++m) {
      const double k = m < 2 ? kFrontK : kRearK;
      e += 0.5 * k * std::pow(out[names[6 + m]][i], 2);
      const double dy = q(1, i) - up * q(3, i) + ahead[m] * q(5, i);
      const double dx = q(0, i) + up * q(4, i) - left[m] * q(5, i);
      e += 0.5 * kKLat[m / 2] * dy * dy + 0.5 * kKLong[m / 2] * dx * dx;
    }
    return e;
  };
  const std::size_t start = static_cast<std::size_t>(0.1 * fs) + 2;  // after the step
  const std::size_t end = out["x_disp"].size() - 1;
  const double e0 = energy(start);
  ASSERT_GT(e0, 0.5);
  double worst_rise = 0.0;
  for (std::size_t i = start + 1; i < end; ++i) {
    worst_rise = std::max(worst_rise, (energy(i) - energy(i - 1)) / e0);
  }
  EXPECT_LE(worst_rise, 1e-6) << "energy grew by " << worst_rise << " of E0 in one step";
  // As for cab_3dof, the warped frame keeps some potential energy in the mounts at rest.
  EXPECT_LT(energy(end - 1), 0.7 * e0);
  RecordProperty("worst_relative_rise", std::to_string(worst_rise));
}

}  // namespace
}  // namespace sprung::sim
