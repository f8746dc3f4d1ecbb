// The outstanding-batch bookkeeping both population algorithms share: matching told results
// to the candidates of the last Ask, whatever order they arrive in, and turning a result into
// an Individual. Pure functions; thread-compatible.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_BATCH_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_BATCH_H_

#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/algorithms/algorithm.h"
#include "coordinator/algorithms/pareto.h"

namespace sprung::coordinator {

// The result of each candidate of `batch`, in batch order (so in id order: the algorithms
// issue ids sequentially). INVALID_ARGUMENT, naming the id and what is wrong, when there is
// no outstanding batch, a result's id is not in it or repeats, a candidate has no result, or
// a successful result's objectives/violations have the wrong size or a violation is negative.
// Pointers refer into `results`.
absl::StatusOr<std::vector<const PointResult*>> MatchResults(
    const std::vector<CandidatePoint>& batch, const std::vector<PointResult>& results,
    const Problem& problem);

// An Individual for a candidate and its result. A result that is ok but carries a non-finite
// objective or violation is held as failed: a diverged simulation must not win on NaN.
Individual MakeIndividual(const CandidatePoint& candidate, const PointResult& result);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_BATCH_H_
