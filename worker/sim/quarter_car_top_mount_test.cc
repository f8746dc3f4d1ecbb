// The seed-000 quarter vehicle with its damper top mount, through the public Prepare/Evaluate
// path and the solver.
#include "worker/sim/models/topology.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "worker/sim/evaluate.h"
#include "worker/sim/modal.h"
#include "worker/sim/models/compiled_model.h"
#include "worker/sim/solver/solver.h"

namespace sprung::sim {
namespace {

ScenarioSpec Sine(double frequency, double amplitude, double duration) {
  ScenarioSpec s;
  s.name = "sine";
  s.duration = duration;
  s.sample_rate = 1000.0;
  s.excitation.type = "sine";
  s.excitation.parameters = {{"amplitude", amplitude}, {"frequency", frequency}};
  return s;
}

// The `output` series of one candidate with `parameters` on `input`'s first scenario.
std::vector<double> Series(EvaluateInput input, const std::string& output,
                           const std::map<std::string, double>& parameters) {
  input.series = {{input.scenarios[0].name, output}};
  absl::StatusOr<std::unique_ptr<PreparedRequest>> prepared = Prepare(input);
  EXPECT_TRUE(prepared.ok()) << prepared.status();
  if (!prepared.ok()) return {};
  CandidateResult r = (*prepared)->Evaluate({"c", parameters});
  EXPECT_EQ(r.status, EvaluationStatus::kOk) << r.message;
  EXPECT_EQ(r.series.size(), 1u);
  return r.series.empty() ? std::vector<double>{} : r.series[0].values;
}

TEST(QuarterCarTopMount, StiffLinearMountFollowsQuarterCarRoadSineResponseWithinOnePercent) {
  const std::map<std::string, double> common = {{"ks", 32000.0}, {"kt", 320000.0}, {"ct", 200.0}};
  std::map<std::string, double> qc = common, tm = common;
  qc.insert({{"ms", 270.8}, {"mu", 46.5}, {"cs", 1500.0}});
  // A linear mount 1e8 N/m: its corner frequency k / c is 10 kHz.
  tm.insert({{"mb", 270.8},
             {"mw", 46.5},
             {"c", 1500.0},
             {"ke1", 1e8},
             {"ke3", 0.0},
             {"ffr_max", 0.0},
             {"kd", 0.0}});
  for (double f : {1.5, 12.0}) {
    for (const char* output : {"body_acc", "wheel_disp"}) {
      EvaluateInput a, b;
      a.model.topology = "quarter_car";
      b.model.topology = "quarter_car_top_mount";
      a.scenarios = b.scenarios = {Sine(f, 0.01, 3.0)};
      std::vector<double> ya = Series(a, output, qc), yb = Series(b, output, tm);
      ASSERT_EQ(ya.size(), yb.size());
      double diff = 0.0, peak = 0.0;
      for (size_t k = 0; k < ya.size(); ++k) {
        diff = std::max(diff, std::abs(ya[k] - yb[k]));
        peak = std::max(peak, std::abs(ya[k]));
      }
      std::printf("%s at %.1f Hz: worst difference %.3g of peak %.4g\n", output, f, diff, peak);
      EXPECT_LT(diff, 0.01 * peak) << output << " at " << f << " Hz";
    }
  }
}

TEST(QuarterCarTopMount, StartsAndStaysAtStaticEquilibriumWithoutRoadInput) {
  ModelSpec spec;
  spec.topology = "quarter_car_top_mount";
  absl::StatusOr<std::unique_ptr<CompiledModel>> compiled = CompiledModel::Compile(spec);
  ASSERT_TRUE(compiled.ok()) << compiled.status();
  absl::StatusOr<std::vector<double>> values = (*compiled)->Resolve({});
  ASSERT_TRUE(values.ok()) << values.status();
  std::unique_ptr<DynamicModel> model = (*compiled)->Instantiate(*values);
  std::vector<int> outputs;
  for (int i = 0; i < model->num_outputs(); ++i) outputs.push_back(i);
  std::vector<ChannelDrive> drives(1);  // no excitation: u = 0
  std::vector<std::vector<double>> records;
  SimulationSummary summary = Simulate(*model, drives, 1.0, 200.0, outputs, &records);
  ASSERT_TRUE(summary.ok()) << summary.message;
  for (size_t i = 0; i < records.size(); ++i) {
    for (double y : records[i]) {
      ASSERT_EQ(y, 0.0) << (*compiled)->info().outputs[i].name;
    }
  }
}

TEST(QuarterCarTopMount, Iso8608RoadRunsThroughPrepareEvaluateAndReportsTmdAndEqualStrutForces) {
  EvaluateInput in;
  in.model.topology = "quarter_car_top_mount";
  ScenarioSpec road;
  road.name = "road";
  road.duration = 10.0;
  road.sample_rate = 500.0;
  road.speed = 60.0 / 3.6;  // ref. 000's 60 km/h
  road.excitation.type = "iso8608";
  road.excitation.road_class = "C";
  in.scenarios.push_back(road);
  for (const char* output : {"tmd", "body_acc"}) {
    MetricSpec m;
    m.scenario = "road";
    m.output = output;
    m.kind = "rms";
    in.metrics.push_back(m);
  }
  in.series = {{"road", "damper_force"}, {"road", "mount_force"}, {"road", "tmd"}};
  absl::StatusOr<std::unique_ptr<PreparedRequest>> prepared = Prepare(in);
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  CandidateResult r = (*prepared)->Evaluate({"nominal", {}});
  ASSERT_EQ(r.status, EvaluationStatus::kOk) << r.message;
  const double tmd = r.metrics.at("road/tmd/rms");
  const double acc = r.metrics.at("road/body_acc/rms");
  std::printf("ISO 8608 class C at 60 km/h: RMS TMD %.3g mm, RMS body acc %.3g m/s^2\n",
              tmd * 1000.0, acc);
  EXPECT_GT(tmd, 1e-5);  // the mount deforms: a tenth of a millimetre or more
  EXPECT_LT(tmd, 5e-3);  // but stays a rubber mount's few millimetres
  ASSERT_EQ(r.series.size(), 3u);
  EXPECT_EQ(r.series[0].values, r.series[1].values);
  // A softer mount deforms more (ref. 000's trade-off).
  CandidateResult soft = (*prepared)->Evaluate({"soft", {{"ke1", 2.5e5}}});
  ASSERT_EQ(soft.status, EvaluationStatus::kOk) << soft.message;
  EXPECT_GT(soft.metrics.at("road/tmd/rms"), tmd);
}

TEST(QuarterCarTopMount, UserElementsJoinTheMainSpringAndThePowerLawRolesAreAddressable) {
  EvaluateInput in;
  in.model.topology = "quarter_car_top_mount";
  ConnectionSpec extra;
  extra.name = "suspension";
  extra.elements = {{"bump_stop", "stop", {{"gap_compression", 0.005}, {"k", 1e6}}}};
  in.model.connections = {extra};
  in.scenarios = {Sine(1.5, 0.03, 3.0)};
  MetricSpec m;
  m.output = "susp_travel";
  m.kind = "max_abs";
  in.metrics = {m};
  absl::StatusOr<std::unique_ptr<PreparedRequest>> prepared = Prepare(in);
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  CandidateResult free = (*prepared)->Evaluate({"free", {{"stop.k", 0.0}}});
  CandidateResult stopped = (*prepared)->Evaluate({"stopped", {{"strut.cp", 300.0}}});
  ASSERT_EQ(free.status, EvaluationStatus::kOk) << free.message;
  ASSERT_EQ(stopped.status, EvaluationStatus::kOk) << stopped.message;
  EXPECT_LT(stopped.metrics.begin()->second, free.metrics.begin()->second);
}

TEST(QuarterCarTopMount, ModalAnalysisFindsBodyAndWheelHopModesOfSeed000Defaults) {
  ModelSpec spec;
  spec.topology = "quarter_car_top_mount";
  absl::StatusOr<ModalResult> modes = ModalAnalysis(spec);
  ASSERT_TRUE(modes.ok()) << modes.status();
  ASSERT_EQ(modes->modes.size(), 2u);
  // Undamped, strut linearised as its damper: body ~sqrt(ks kt / (ks + kt) / mb), wheel hop
  // ~sqrt((ks + kt) / mw).
  std::printf("modes %.3f Hz, %.3f Hz\n", modes->modes[0].undamped_hz, modes->modes[1].undamped_hz);
  EXPECT_NEAR(modes->modes[0].undamped_hz, 1.6, 0.1);
  EXPECT_NEAR(modes->modes[1].undamped_hz, 13.9, 0.3);
}

}  // namespace
}  // namespace sprung::sim
