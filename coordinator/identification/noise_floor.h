// The measurement noise a record carries, estimated from a fitted model's residual, and the
// error that noise alone gives: the floor below which no model can fit, against which the
// identification says whether its final model still misses structure (residual_structure.h).
//
// The estimate assumes white noise and a record whose signal and model error lie below 40 %
// of the Nyquist frequency: per mapped output it takes the median of the fit residual's Welch
// spectrum over 0.4-0.8 x Nyquist (the median shrugs off a stray peak; its bias for the
// spectrum's chi-square spread is corrected), and white noise of that density has variance
// PSD x fs / 2. The floor is the validation error that noise gives: sum_o w_o sigma_o^2 /
// var_o / sum_o w_o over the validation window, the normalisation of simulation.h. A record
// resampled with a steep anti-alias filter biases it low; model error that reaches into the
// band (a record sampled barely above its dynamics, or the harmonics of a stop) biases it
// high, which `slope` detects. Pure function; thread-safe.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_NOISE_FLOOR_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_NOISE_FLOOR_H_

#include <vector>

#include "coordinator/identification/problem.h"
#include "coordinator/identification/simulation.h"

namespace sprung::coordinator::identification {

struct NoiseFloor {
  bool estimated = false;     // false: frequency-domain fit or too short a window
  double error = 0.0;         // the validation error the noise alone gives
  std::vector<double> rms;    // per mapped output, the noise RMS (model units)
  double f_low = 0.0, f_high = 0.0;  // band of the estimate, Hz
  // The residual's median density in the lower half of the band over the upper half's
  // (largest over the outputs): about 1 for white noise. Above 1.5 the residual still falls
  // across the band, model error reaches into it and the floor is an upper bound.
  double slope = 0.0;
  bool upper_bound = false;
};

// REQUIRES: `response` was run with keep_series and is ok.
NoiseFloor EstimateNoiseFloor(const IdentificationProblem& problem, const Simulation& sim,
                              const PointResponse& response);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_NOISE_FLOOR_H_
