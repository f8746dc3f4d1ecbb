// Designs of experiments: full factorials with any number of levels per factor, replicated, blocked
// by whole replicates and randomised within blocks (the 2^3 of the quarter-car rig DOE paper,
// docs/references.md, 003, with cam speed as the block), and Latin hypercube samples (McKay,
// Beckman and Conover, 1979). Both draw from Random, so one seed gives the same design on every
// platform. Pure functions; thread-safe.
//
//   FullFactorialOptions options;
//   options.factors = {{"K", 18000, 26000}, {"C", 418, 673}, {"M", 41, 81}};
//   options.replicates = 2;
//   options.blocks = 2;
//   SPRUNG_ASSIGN_OR_RETURN(Design design, FullFactorial(options));
#ifndef SPRUNG_COORDINATOR_ANALYSIS_DOE_DESIGN_H_
#define SPRUNG_COORDINATOR_ANALYSIS_DOE_DESIGN_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace sprung::analysis {

struct DoeFactor {
  std::string name;
  double low = -1.0;  // natural units; coded -1
  double high = 1.0;  // coded +1; > low
  int levels = 2;     // full factorial only: equally spaced from low to high, >= 2
};

struct DesignRun {
  int standard_order = 0;      // 1-based; the first factor changes fastest (Yates order)
  int run_order = 0;           // 1-based order in which to run it
  int replicate = 1;           // 1-based
  int block = 1;               // 1-based
  std::vector<double> coded;   // in [-1, 1], one per factor
  std::vector<double> values;  // natural units
};

struct Design {
  std::vector<DoeFactor> factors;
  std::vector<DesignRun> runs;  // sorted by run_order
};

struct FullFactorialOptions {
  std::vector<DoeFactor> factors;  // >= 1, distinct non-empty names
  // Copies of the whole factorial. More replicates estimate pure error. >= 1.
  int replicates = 1;
  // Blocks made of whole replicates, so no effect is confounded with blocks: replicates must
  // be a multiple of blocks. (Blocking a single replicate on a high-order interaction is not
  // offered.) >= 1.
  int blocks = 1;
  // Shuffle the run order within each block; false keeps standard order. Randomising guards
  // the effects against drift in the rig (warm-up, wear) that would otherwise alias them.
  bool randomize = true;
  uint64_t seed = 0;

  // OK, or INVALID_ARGUMENT naming the field (factors[i].levels, replicates, ...).
  absl::Status Validate() const;
};

// prod(levels) * replicates runs. INVALID_ARGUMENT from Validate, or when the design would
// exceed 1,000,000 runs.
absl::StatusOr<Design> FullFactorial(const FullFactorialOptions& options);

struct LatinHypercubeOptions {
  std::vector<DoeFactor> factors;  // levels is ignored
  int points = 10;                 // >= 1; each factor's range is cut into this many bins
  // true: the centre of each bin; false: a uniform point within it. Centred samples are
  // reproducible by hand; jittered ones avoid every point sharing the same grid.
  bool centered = false;
  uint64_t seed = 0;

  absl::Status Validate() const;
};

// `points` runs, each factor's bins permuted independently so every bin of every factor
// holds exactly one point. Draws: for each factor in order, a Fisher-Yates permutation then
// (when not centred) one jitter per point. Runs are in generation order, one block.
absl::StatusOr<Design> LatinHypercube(const LatinHypercubeOptions& options);

}  // namespace sprung::analysis

#endif  // SPRUNG_COORDINATOR_ANALYSIS_DOE_DESIGN_H_
