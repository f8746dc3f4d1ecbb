// For the identification tests (engine and io/): the quarter car (a corner of the sports car of
// docs/references.md, 004, sweeps and TOPSIS: ks 29300 N/m, cs 3000 N s/m) on a random road
// (0.5-15 Hz, 15 mm RMS), 5 s at 100 Hz with 1 % measurement noise, its truth carrying
// `hidden` elements in the suspension connection; and the identification of ks and cs from its
// body acceleration and suspension travel (fit 0-3 s, validation 3-5 s, effects into the
// suspension). Header-only; tests change the problem as they need. Value() reads a fitted
// parameter of a step.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_TESTING_QUARTER_CAR_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_TESTING_QUARTER_CAR_H_

#include <cmath>
#include <string>
#include <vector>

#include "coordinator/identification/identify.h"
#include "coordinator/identification/problem.h"
#include "coordinator/identification/testing/synthetic.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification::testing {

inline IdentificationProblem QuarterCarProblem(const std::vector<sim::ElementSpec>& hidden) {
  constexpr double kRate = 100.0;
  sim::ModelSpec truth{"quarter_car", {}, {{"ks", 29300.0}, {"cs", 3000.0}}};
  if (!hidden.empty()) truth.connections.push_back({"suspension", false, hidden});
  SyntheticOptions options;
  options.sample_rate = kRate;
  options.noise = 0.01;
  absl::StatusOr<Record> record = SimulateRecord(
      truth, {{"road", BandLimitedNoise(static_cast<int>(5 * kRate), kRate, 0.5, 15.0, 0.015, 3)}},
      {"body_acc", "susp_travel"}, options, "drive");
  EXPECT_TRUE(record.ok()) << record.status();
  IdentificationProblem p;
  p.name = "quarter car";
  p.model = {"quarter_car", {}, {}};
  if (record.ok()) p.records = {*record};
  p.inputs = {{"road", "road"}};
  p.outputs = {{"body_acc", "body_acc"}, {"susp_travel", "susp_travel"}};
  p.parameters = {{"ks", {}, 10000.0, 60000.0, 20000.0}, {"cs", {}, 500.0, 8000.0, 2000.0}};
  p.fit = {"drive", 0.0, 3.0};
  p.validation = {"drive", 3.0, 0.0};
  p.sites.connections = {"suspension"};
  p.sites.deflection_output = "susp_travel";
  p.sites.force_output = "susp_force";
  p.sites.damping_parameter = "cs";
  p.budget.generations = 3;
  p.budget.lm_iterations = 50;
  return p;
}

// The fitted value of `name` in `step` (a test failure and NaN when it has none).
inline double Value(const Step& step, const std::string& name) {
  for (const ParameterEstimate& p : step.fit.parameters) {
    if (p.name == name) return p.value;
  }
  ADD_FAILURE() << "no parameter " << name;
  return NAN;
}

}  // namespace sprung::coordinator::identification::testing

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_TESTING_QUARTER_CAR_H_
