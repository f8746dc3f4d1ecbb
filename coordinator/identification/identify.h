// The identification loop: fit (MIGA global search, then Levenberg-Marquardt), diagnose the
// residual, screen every candidate effect of the library (a short fit of the model with it, all
// parameters free), refit the best ones longer, accept one only if it lowers both the
// held-out validation error and the BIC, and repeat until none is accepted
// (docs/identification.md). Runs through an Evaluator, so the same engine runs in-process or
// on a worker pool; a step callback reports progress and a cancellation flag stops it.
//
// This header is the engine's entry; identify.cc holds the loop. Its pieces: objective.h (the
// points a fit evaluates), fit.h (global search and least squares), diagnosis.h (residual,
// spectra, motion scales), screening.h (candidates tried), acceptance.h (the rules an effect
// must pass), elimination.h (effects taken out again), residual_structure.h (what remains) and
// loop_state.h (the state between steps, to and from a resume point).
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_IDENTIFY_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_IDENTIFY_H_

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "coordinator/dispatch/evaluator.h"
#include "coordinator/identification/noise_floor.h"
#include "coordinator/identification/problem.h"
#include "coordinator/identification/simulation.h"

namespace sprung::coordinator::identification {

struct ParameterEstimate {
  std::string name;
  double value = 0.0;
  double std_error = 0.0;
  double lower = 0.0;
  double upper = 0.0;
};

// A constraint at the fitted point.
struct LimitCheck {
  std::string name;
  double value = 0.0;      // worst over the records
  double bound = 0.0;
  bool at_least = false;
  double violation = 0.0;  // 0: kept
};

struct FitSummary {
  std::vector<ParameterEstimate> parameters;
  std::vector<std::vector<double>> correlation;
  std::vector<std::string> warnings;
  std::vector<LimitCheck> constraints;
  double fit_error = 0.0;         // normalised (see simulation.h)
  double validation_error = 0.0;
  double bic = 0.0;               // n ln(RSS / n) + k ln n on the fit residual
  int n = 0;
  int k = 0;
  int lm_iterations = 0;
  double condition = 0.0;
};

// The residual of a fit, for plots: first mapped output over the fit window.
struct Diagnosis {
  double sample_rate = 0.0;
  std::vector<double> measured, simulated, residual;  // fit window, first output
  std::vector<double> frequency, residual_psd, measured_psd;  // Welch, one-sided
  std::vector<double> deflection, velocity;  // site connection (empty when not configured)
  std::vector<double> validation_measured, validation_simulated;
};

struct CandidateScore {
  std::string effect;
  std::string description;
  double screened_error = 0.0;   // fit error after the short screening fit
  double explained = 0.0;        // fraction of the residual's sum of squares it removes
  bool refitted = false;
  double fit_error = 0.0;        // after the full refit
  double validation_error = 0.0;
  double delta_bic = 0.0;
  bool accepted = false;
  std::string verdict;           // why accepted or refused
};

struct Step {
  int index = 0;                 // 0: the nominal model
  std::string effect;            // added (or removed) in this step (empty for step 0)
  bool removed = false;          // backward elimination took `effect` out
  std::string description;
  FitSummary fit;
  sim::ModelSpec model;          // the model of this step (fitted values in `fit`)
  double delta_bic = 0.0;        // against the previous step
  // Relative change of the parameters the previous step already had (value_now / before - 1).
  std::vector<std::pair<std::string, double>> moved;
  std::vector<CandidateScore> candidates;  // the screening that followed this fit
  Diagnosis diagnosis;
  int evaluations = 0;           // in this step (fit + screening)
};

// The fitted force map and its profiles.
struct ResidualForceMap {
  std::vector<double> deflection;          // node positions, m
  std::vector<double> rate;                // m/s
  std::vector<std::vector<double>> force;  // [deflection node][rate node], N
  // The force averaged over the other variable, weighted by where the fit window's samples
  // lie: what the map adds along the travel and along the rate.
  std::vector<double> by_deflection, by_rate;
  std::vector<std::vector<double>> samples;  // [i][j] fit-window samples around each node
};

// What the final model still misses (residual_structure.h).
struct RemainingStructure {
  NoiseFloor noise;
  double validation_error = 0.0;  // of the final model
  double ratio = 0.0;             // validation_error / noise floor (0: no floor estimated)
  bool remains = false;           // ratio above Acceptance::structure_ratio, or the map wins
  double excess = 0.0;            // sqrt(validation_error^2 - floor^2): what noise leaves
  bool mapped = false;            // the force map was fitted
  double map_fit_error = 0.0;
  double map_validation_error = 0.0;  // the bound any added site force could reach
  ResidualForceMap map;
  std::string where;              // where the map's force acts; empty when not mapped
  std::string summary;            // one sentence for the CLI and the report
  int evaluations = 0;
};

struct IdentificationResult {
  std::string name;
  std::vector<Step> steps;
  std::vector<std::string> effects;  // accepted, in order
  double initial_validation_error = 0.0;
  double final_validation_error = 0.0;
  RemainingStructure structure;
  int evaluations = 0;
};

// One batch of points the engine evaluated, for whoever keeps every evaluation (the
// coordinator stores them). Pointers are valid during the call only.
struct EvaluatedBatch {
  int step = 0;                  // the step being fitted or tried (0: the nominal model)
  std::string phase;             // "nominal: global search", "screen bump_stop", ...
  const std::vector<FitParameter>* parameters = nullptr;  // of the model under test
  const std::vector<Eigen::VectorXd>* points = nullptr;   // full points, parameters order
  const std::vector<PointResponse>* responses = nullptr;  // one per point
};

struct ResumePoint;  // resume.h

struct RunControl {
  const std::atomic<bool>* cancelled = nullptr;   // CANCELLED when set
  std::function<void(const Step&)> on_step;       // after every completed step
  // After every evaluated batch, before the engine uses it; an error stops the run with it.
  std::function<absl::Status(const EvaluatedBatch&)> on_evaluated;
  // Passed to the evaluator (EvaluateControl::on_waiting): the pool is unreachable or back.
  std::function<void(bool, const std::string&)> on_waiting;
  // At the start of every step's screening: the state to continue from after a restart. Not
  // called for the point a run resumed from.
  std::function<void(const ResumePoint&)> on_resume_point;
  // Continue from this point instead of fitting the nominal model (nullptr: from the start).
  // The problem must be the one the point was taken with.
  const ResumePoint* resume_from = nullptr;
};

// A rough upper estimate of the evaluations Identify makes (every allowed step tried, every
// iteration used), for progress and for refusing an oversized budget before it runs.
int64_t EstimatedEvaluations(const IdentificationProblem& problem);

// REQUIRES nothing: the problem is validated first (INVALID_ARGUMENT naming the field).
absl::StatusOr<IdentificationResult> Identify(const IdentificationProblem& problem,
                                              Evaluator& evaluator, const RunControl& control = {});

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_IDENTIFY_H_
