// Hypervolume (S-metric): the measure of the region dominated by a set of points and bounded
// by a reference point, all objectives minimised. Exact. Pure functions; thread-compatible.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_HYPERVOLUME_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_HYPERVOLUME_H_

#include <vector>

#include "absl/status/statusor.h"

namespace sprung::coordinator {

// Two objectives: sort by the first and sweep, O(N log N). Points not strictly better than
// the reference in both coordinates contribute nothing; dominated and repeated points are
// harmless. REQUIRES: every point and `reference` have 2 finite coordinates.
double Hypervolume2D(const std::vector<std::vector<double>>& points,
                     const std::vector<double>& reference);

// Any number of objectives by slicing along the last objective (HSO, While et al. 2006) down
// to the 2-D sweep: O(N^(d-1) log N), meant for fronts of a few hundred points and up to
// four objectives. Dispatches to Hypervolume2D for d == 2.
// INVALID_ARGUMENT when dimensions disagree, are zero, or a value is not finite.
absl::StatusOr<double> Hypervolume(const std::vector<std::vector<double>>& points,
                                   const std::vector<double>& reference);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_HYPERVOLUME_H_
