// Dynamic stiffness of a force element or assembly (e.g. series_damper_mount), as a component rig
// measures it and Kaldas et al. (docs/references.md, 000) report it (N/mm against frequency): the
// element is driven with x(t) = A sin(2 pi f t) (HarmonicDrive), the transient is skipped, and the
// first harmonic of the force is taken by Fourier projection over whole analysed cycles,
//
//     F1 = K' A sin(w t) + K'' A cos(w t),      K* = K' + i K'',
//
// K' the storage (in-phase) and K'' the loss (quadrature) stiffness; |K*| = |F1| / A and the
// loss angle atan2(K'', K'). For a nonlinear element these describe the fundamental only and
// depend on the amplitude. Pure functions; thread-safe.
//
//   SPRUNG_ASSIGN_OR_RETURN(
//       auto points, DynamicStiffness({"series_damper_mount", "strut", {{"ke1", 8e5}}}, 1e-4,
//                                     {1, 10, 50, 100}));
//   for (const auto& p : points) print(p.frequency_hz, p.magnitude / 1000.0);  // N/mm
#ifndef SPRUNG_WORKER_SIM_ANALYSIS_DYNAMIC_STIFFNESS_H_
#define SPRUNG_WORKER_SIM_ANALYSIS_DYNAMIC_STIFFNESS_H_

#include <vector>

#include "absl/status/statusor.h"
#include "worker/sim/analysis/harmonic_drive.h"
#include "worker/sim/elements/element.h"
#include "worker/sim/spec.h"

namespace sprung::sim {

struct DynamicStiffnessPoint {
  double frequency_hz = 0.0;
  double magnitude = 0.0;         // |K*| = |F1| / A, N/m
  double loss_angle = 0.0;        // rad, atan2(K'', K'); pi/2 for a pure damper
  double storage = 0.0;           // K', N/m (in phase with x)
  double loss = 0.0;              // K'', N/m (in phase with v); w c for a damper c
  double mean_force = 0.0;        // N, the zeroth harmonic (nonzero for asymmetric elements)
  double energy_per_cycle = 0.0;  // J, the loop area: mean over analysed cycles of integral F dx
};

// One point for an already built element. REQUIRES: nothing; errors as DriveSine's.
absl::StatusOr<DynamicStiffnessPoint> DynamicStiffnessAt(const ForceElement& element,
                                                         double amplitude, double frequency_hz,
                                                         const HarmonicDriveOptions& options = {});

// The element an ElementSpec describes (roles it leaves unset take the type's defaults), at every
// frequency. INVALID_ARGUMENT naming the field ("element.type", "element.parameters.k",
// "frequencies_hz[2]", "amplitude") for a bad spec or input.
absl::StatusOr<std::vector<DynamicStiffnessPoint>> DynamicStiffness(
    const ElementSpec& element, double amplitude, const std::vector<double>& frequencies_hz,
    const HarmonicDriveOptions& options = {});

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ANALYSIS_DYNAMIC_STIFFNESS_H_
