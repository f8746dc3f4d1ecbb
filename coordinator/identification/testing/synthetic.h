// Synthetic "measured" records for tests and examples: a truth model driven by band-limited
// random inputs, its outputs recorded with white measurement noise. Deterministic (project
// PRNG). Pure functions; thread-safe. In sprung_identification_testing, which only tests (and
// tests/support) link.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_TESTING_SYNTHETIC_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_TESTING_SYNTHETIC_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/identification/problem.h"

namespace sprung::coordinator::identification {

// Sum of `count` sines with log-spaced frequencies in [f_low, f_high] Hz and random phases,
// scaled to `rms`, sampled at k / sample_rate for k < n.
std::vector<double> BandLimitedNoise(int n, double sample_rate, double f_low, double f_high,
                                     double rms, std::uint64_t seed, int count = 60);

struct SyntheticOptions {
  double sample_rate = 100.0;
  // Measurement noise: white, RMS this fraction of each output's RMS.
  double noise = 0.01;
  std::uint64_t seed = 1;
};

// Simulates `truth` with each input channel driven by its series (all of length n) and
// returns a Record named `name` with one column per input channel and per output (outputs
// noisy), named as the channels and outputs.
absl::StatusOr<Record> SimulateRecord(const sim::ModelSpec& truth,
                                      const std::vector<std::pair<std::string, std::vector<double>>>& inputs,
                                      const std::vector<std::string>& outputs,
                                      const SyntheticOptions& options, const std::string& name);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_TESTING_SYNTHETIC_H_
