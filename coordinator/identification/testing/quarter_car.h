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

// The names of a quarter-car model; the defaults are the built-in quarter_car's. A user's
// definition (ModelSpec.definition) names its own, with parameters ks and cs.
struct QuarterCarNames {
  sim::ModelSpec model{"quarter_car", {}, {}};
  std::string input = "road";
  std::string connection = "suspension";
  std::string body_acc = "body_acc";
  std::string travel = "susp_travel";
  std::string force = "susp_force";
};

inline IdentificationProblem QuarterCarProblem(const std::vector<sim::ElementSpec>& hidden,
                                               const QuarterCarNames& names = {}) {
  constexpr double kRate = 100.0;
  sim::ModelSpec truth = names.model;
  truth.parameters = {{"ks", 29300.0}, {"cs", 3000.0}};
  if (!hidden.empty()) truth.connections.push_back({names.connection, false, hidden});
  SyntheticOptions options;
  options.sample_rate = kRate;
  options.noise = 0.01;
  absl::StatusOr<Record> record = SimulateRecord(
      truth,
      {{names.input, BandLimitedNoise(static_cast<int>(5 * kRate), kRate, 0.5, 15.0, 0.015, 3)}},
      {names.body_acc, names.travel}, options, "drive");
  EXPECT_TRUE(record.ok()) << record.status();
  IdentificationProblem p;
  p.name = "quarter car";
  p.model = names.model;
  if (record.ok()) p.records = {*record};
  p.inputs = {{names.input, names.input}};
  p.outputs = {{names.body_acc, names.body_acc}, {names.travel, names.travel}};
  p.parameters = {{"ks", {}, 10000.0, 60000.0, 20000.0}, {"cs", {}, 500.0, 8000.0, 2000.0}};
  p.fit = {"drive", 0.0, 3.0};
  p.validation = {"drive", 3.0, 0.0};
  p.sites.connections = {names.connection};
  p.sites.deflection_output = names.travel;
  p.sites.force_output = names.force;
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
