// Latin hypercube designs (McKay, Beckman and Conover 1979): n points in which every variable's
// range is cut into n equal strata holding one point each, so even a small initial design
// covers every variable's whole range. Thread-compatible; randomness only from the Random given.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_LATIN_HYPERCUBE_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_LATIN_HYPERCUBE_H_

#include <vector>

#include "common/random.h"
#include "coordinator/algorithms/algorithm.h"

namespace sprung::coordinator {

// n points of [0, 1)^d: coordinate i of point k is (pi_i(k) + U) / n with pi_i a uniformly
// random permutation (Fisher-Yates) and U uniform in [0, 1). Draws d (2n - 1) numbers, variable
// by variable. REQUIRES: n >= 1, d >= 1.
std::vector<std::vector<double>> LatinHypercube(int n, int d, Random& rng);

// The same design on a problem's variables: continuous ones scaled to [lower, upper]; integer
// and level variables take the value whose equal share of [0, 1) the coordinate falls in, so
// their values are stratified too (each drawn about n / (number of values) times).
std::vector<std::vector<double>> LatinHypercubeDesign(const std::vector<Variable>& variables, int n,
                                                      Random& rng);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_LATIN_HYPERCUBE_H_
