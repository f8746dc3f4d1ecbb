// Virtual iteration (docs/references.md, 002, cab suspension matching by multi-island GA, whose
// cab inputs are rebuilt this way): reconstruct a model's input channels from measured
// responses by X_{n+1} = X_n + gain F^+ (Y_target - Y_n), with F the FRF matrix (outputs x
// inputs) estimated from one simulated run with independent white-noise inputs (H1 = S_yu
// S_uu^-1, Welch averaging with Hann segments) and F^+ its regularised pseudo-inverse per
// frequency. Corrections are applied in [f_low, f_high] only (a displacement
// input to an acceleration output has no gain at DC). Runs through the Evaluator.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_VIRTUAL_ITERATION_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_VIRTUAL_ITERATION_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/dispatch/evaluator.h"
#include "worker/sim/spec.h"

namespace sprung::coordinator::identification {

struct VirtualIterationProblem {
  sim::ModelSpec model;
  double sample_rate = 0.0;
  std::vector<std::string> inputs;            // model input channels to reconstruct
  std::vector<std::string> outputs;           // model outputs that were measured
  std::vector<std::vector<double>> targets;   // per output, all of one length N
  int iterations = 8;
  double gain = 1.0;          // relaxation of each correction
  double f_low = 0.5;         // Hz, band of the correction
  double f_high = 0.0;        // 0: Nyquist
  double noise_rms = 0.01;    // white-noise input RMS (model units) for the FRF run
  double regularisation = 1e-6;  // relative Tikhonov term of the FRF inverse
  int segment = 256;          // FRF segment length (samples)
  std::uint64_t seed = 1;
};

struct VirtualIterationStep {
  int iteration = 0;                 // 0: the first (zero-input) run
  double error = 0.0;                // RMS over outputs of |Y_target - Y_n| / RMS(Y_target)
  std::vector<double> output_errors;
};

struct VirtualIterationResult {
  std::vector<std::vector<double>> inputs;  // reconstructed, per channel, N samples
  std::vector<VirtualIterationStep> steps;
};

// Told each step's errors as soon as its run is back (progress); may be empty.
using VirtualIterationObserver = std::function<void(const VirtualIterationStep&)>;

// INVALID_ARGUMENT naming the field for empty or ragged targets, unknown channels or outputs.
absl::StatusOr<VirtualIterationResult> VirtualIteration(const VirtualIterationProblem& problem,
                                                        Evaluator& evaluator,
                                                        const EvaluateControl& control = {},
                                                        const VirtualIterationObserver& on_step = {});

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_VIRTUAL_ITERATION_H_
