// Internal to evaluate.cc: the immutable plan a request compiles to, and the PreparedRequest
// that evaluates candidates against it. Everything here is built once by Prepare() and only
// read afterwards, so Evaluate may run on several threads at once.
#ifndef SPRUNG_WORKER_SIM_PREPARED_REQUEST_H_
#define SPRUNG_WORKER_SIM_PREPARED_REQUEST_H_

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "worker/sim/evaluate.h"
#include "worker/sim/excitation/excitation.h"
#include "worker/sim/models/compiled_model.h"
#include "worker/sim/solver/input_grid.h"
#include "worker/sim/solver/solver.h"
#include "worker/sim/spec.h"

namespace sprung::sim::evaluate_internal {

struct PreparedScenario {
  ScenarioSpec spec;
  std::int64_t samples = 0;
  // Non-empty when the scenario exceeds the Limits: every candidate is then kInvalid with this
  // message, and no excitation is built (a road for an over-long record may be huge).
  std::string limit_error;
  std::vector<std::unique_ptr<Excitation>> excitations;  // one per input channel
  std::vector<double> nominal_offsets;  // axle offsets the excitations were built for (m)
  std::vector<int> outputs;             // output indices any metric or series needs
  SolverOptions solver;                 // Prepare's options with the scenario's settings
  bool needed = false;                  // false: no metric or series reads this scenario
  // The inputs sampled on the fixed-step grids the candidates use (shared and thread-safe).
  std::unique_ptr<InputGridCache> input_grids = std::make_unique<InputGridCache>();
};

struct PreparedMetric {
  MetricSpec spec;    // spec.name and spec.scenario filled in
  int scenario = -1;  // index into scenarios (dynamic models)
  int output = -1;    // index into the model's outputs
  int record = -1;    // index into that scenario's `outputs`
  // Dynamic models: one index into the scenario's `outputs` per MetricOutputs(spec) (several
  // for total_value); records[0] == record.
  std::vector<int> records = {};
};

struct PreparedSeries {
  int scenario = -1;
  int output = -1;
  int record = -1;
};

struct Plan {
  std::unique_ptr<CompiledModel> model;
  std::vector<PreparedScenario> scenarios;
  std::vector<PreparedMetric> metrics;
  std::vector<PreparedSeries> series;
  SolverOptions solver;  // what Prepare was given; each scenario's own are in its `solver`
};

class PreparedRequestImpl final : public PreparedRequest {
 public:
  explicit PreparedRequestImpl(Plan plan) : plan_(std::move(plan)) {}
  CandidateResult Evaluate(const Candidate& candidate) const override;
  CandidateResult Evaluate(const Candidate& candidate,
                           const ScenarioObserver& on_scenario) const override;

 private:
  // Fills result metrics (or the failure) for a static model.
  void EvaluateStatic(std::span<const double> values, CandidateResult* result) const;
  void EvaluateDynamic(std::span<const double> values, const ScenarioObserver& on_scenario,
                       CandidateResult* result) const;

  const Plan plan_;
};

}  // namespace sprung::sim::evaluate_internal

#endif  // SPRUNG_WORKER_SIM_PREPARED_REQUEST_H_
