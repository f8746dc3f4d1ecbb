// Maximisation of an acquisition function over the unit box: a seeded random screen (uniform
// points plus Gaussian perturbations of given anchor points, the incumbents, where the next
// improvement usually is), then NLopt's BOBYQA (Powell 2009; COBYLA for one variable, which
// BOBYQA does not accept) from the best few screened points, inside the box. Every point is
// snapped onto the problem's integer and level values before it is scored, so the maximiser
// only ever compares evaluable designs. Thread-compatible; randomness only from the Random given.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_ACQUISITION_SEARCH_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_ACQUISITION_SEARCH_H_

#include <functional>
#include <vector>

#include "Eigen/Core"
#include "common/random.h"
#include "coordinator/algorithms/algorithm.h"

namespace sprung::coordinator {

struct AcquisitionSearchOptions {
  int num_candidates = 2000;         // uniform screen points; as many again / 2 near anchors
  int refine_starts = 4;             // best screened points refined locally
  int refine_max_evaluations = 100;  // acquisition evaluations per local refinement
};

struct AcquisitionMaximum {
  Eigen::VectorXd u;   // snapped, in the unit box
  double value = 0.0;  // may be -infinity when the acquisition vanishes everywhere screened
};

// The best point found for `acquisition` (larger is better; -infinity allowed, NaN treated as
// -infinity). Ties keep the earlier point, so the result depends only on the inputs and rng.
// REQUIRES: options valid (all >= 1 except refine_starts >= 0), variables non-empty.
AcquisitionMaximum MaximizeAcquisition(
    const std::function<double(const Eigen::VectorXd&)>& acquisition,
    const std::vector<Variable>& variables, const std::vector<Eigen::VectorXd>& anchors,
    const AcquisitionSearchOptions& options, Random& rng);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_ACQUISITION_SEARCH_H_
