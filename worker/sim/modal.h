// Modal analysis of a dynamic model's linear part (linear springs and dampers, nonlinear
// elements linearised about zero deflection): natural frequencies, damping ratios and mode
// shapes from the generalised eigenproblem of M, C, K. Pure function; thread-safe.
#ifndef SPRUNG_WORKER_SIM_MODAL_H_
#define SPRUNG_WORKER_SIM_MODAL_H_

#include <map>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "worker/sim/spec.h"

namespace sprung::sim {

struct Mode {
  double undamped_hz = 0.0;       // sqrt of the eigenvalue of M^-1 K, in Hz
  double undamped_rad_s = 0.0;
  double damped_hz = 0.0;         // imaginary part of the damped eigenvalue / 2 pi (0 if overdamped)
  double damping_ratio = 0.0;     // from the damped eigenvalue: -Re(s) / |s|
  std::vector<double> shape;      // undamped mode shape, largest |entry| = 1
};

struct ModalResult {
  std::vector<std::string> dofs;  // names of the degrees of freedom, in `shape` order
  std::vector<Mode> modes;        // sorted by undamped frequency
};

// INVALID_ARGUMENT for a static model, an unknown topology, or bad parameter values
// (message names the parameter). `overrides` replace the model's parameters.
absl::StatusOr<ModalResult> ModalAnalysis(const ModelSpec& model,
                                          const std::map<std::string, double>& overrides = {});

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODAL_H_
