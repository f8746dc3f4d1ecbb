// Evaluates parameter points of a model under identification through an Evaluator and turns
// the simulated outputs into residuals against the measured records: the fit residual vector
// (what least squares minimises), the fit and validation errors, and (on request) the series
// behind them for diagnosis and plots.
//
// Constraints (problem.h OutputLimit) are worker metrics on every simulated record; their
// penalty entries follow the data entries in the fit residual, and fit_error is the data's.
//
// Time domain: error^2 = sum_o w_o MSE_o / var_o / sum_o w_o over the window (the normalised
// RMS error: 0 perfect, 1 no better than the measured mean). Frequency domain: the RMS over
// outputs and band bins of log10 PSD_sim - log10 PSD_measured (the log-PSD least squares of
// Zhao et al.'s cab suspension identification, docs/references.md, 001), Welch with Hann
// segments. Thread-compatible (const methods are thread-safe).
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_SIMULATION_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_SIMULATION_H_

#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "coordinator/dispatch/evaluator.h"
#include "coordinator/identification/problem.h"

namespace sprung::coordinator::identification {

// A model under identification: the spec (with any effects added) and what is fitted.
struct ModelUnderTest {
  sim::ModelSpec model;
  std::vector<FitParameter> parameters;
};

// What one point produced.
struct PointResponse {
  bool ok = false;
  std::string message;           // why it failed
  Eigen::VectorXd residual;      // fit residual, sum of squares = fit_error^2
  double fit_error = 0.0;
  double validation_error = 0.0;
  // Per problem constraint: its worst value over the simulated records, and the violation
  // (0 when kept) the penalty entries at the end of `residual` were made from.
  std::vector<double> limit_values, limit_violations;
  std::string worker;            // where it ran
  double sim_seconds = 0.0;
  // With keep_series: per mapped output, simulated (delayed) over the fit and validation
  // windows; the site deflection and force over the fit window (empty when not configured).
  std::vector<std::vector<double>> fit_outputs, validation_outputs;
  std::vector<double> deflection, force;
};

// One window of one record, resolved to sample indices.
struct Window {
  int scenario = 0;
  int begin = 0;  // first sample
  int end = 0;    // one past the last
  double sample_rate = 0.0;
  std::vector<std::vector<double>> measured;  // per mapped output
};

class Simulation {
 public:
  // REQUIRES: ValidateProblem(problem) ok. INVALID_ARGUMENT if the model (with effects) does not
  // prepare.
  static absl::StatusOr<std::unique_ptr<Simulation>> Create(const IdentificationProblem& problem,
                                                            ModelUnderTest model);

  const ModelUnderTest& model() const { return model_; }
  const Window& fit_window() const { return windows_[0]; }
  const Window& validation_window() const { return windows_[1]; }
  // Number of residual entries (the n of the information criterion): data and constraints.
  int residual_size() const;

  // One response per point (values in model().parameters order). Errors: the evaluator's
  // (CANCELLED, INVALID_ARGUMENT); a failed point is a response with ok = false.
  absl::StatusOr<std::vector<PointResponse>> Run(const std::vector<Eigen::VectorXd>& points,
                                                 Evaluator& evaluator,
                                                 const EvaluateControl& control,
                                                 bool keep_series) const;

 private:
  Simulation() = default;
  // Error and (fit only) residual entries of one window from its simulated outputs.
  double Score(const Window& w, const std::vector<std::vector<double>>& simulated,
               Eigen::VectorXd* residual) const;
  // The constraints' values, violations and penalty entries (appended to p->residual);
  // false when a constraint's metric is missing or not finite.
  bool Limits(const sim::CandidateResult& r, PointResponse* p) const;
  int DataSize() const;
  // The input with sites.lag_input lagged by tau (the shared input itself for tau <= 0).
  std::shared_ptr<const sim::EvaluateInput> LaggedInput(double tau) const;
  // The evaluator's outcomes for the points' candidates, one job per distinct input lag.
  absl::StatusOr<std::vector<Outcome>> Evaluate(const std::vector<Eigen::VectorXd>& points,
                                                const std::vector<sim::Candidate>& candidates,
                                                Evaluator& evaluator,
                                                const EvaluateControl& control) const;

  const IdentificationProblem* problem_ = nullptr;
  ModelUnderTest model_;
  std::shared_ptr<const sim::EvaluateInput> input_;
  std::vector<Window> windows_;          // fit, validation
  std::vector<int> output_series_;       // per scenario: index of the first mapped output
  int series_per_scenario_ = 0;
  int deflection_series_ = -1;           // offset within a scenario's series, or -1
  int force_series_ = -1;
  int delay_parameter_ = -1;
  int lag_parameter_ = -1;
  int records_ = 0;                      // simulated records (scenarios)
};

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_SIMULATION_H_
