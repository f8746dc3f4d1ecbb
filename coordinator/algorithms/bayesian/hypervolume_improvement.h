// Expected hypervolume improvement (EHVI; Emmerich, Giannakoglou and Naujoks 2006) of a
// candidate whose objectives are independent Gaussians N(mean_j, sd_j^2), over a current front
// and a reference point, all objectives minimised. Pure functions; thread-safe.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_HYPERVOLUME_IMPROVEMENT_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_HYPERVOLUME_IMPROVEMENT_H_

#include <vector>

namespace sprung::coordinator {

// Exact 2-D EHVI by the box decomposition of the non-dominated region (Yang et al. 2019,
// "Efficient computation of expected hypervolume improvement using box decomposition
// algorithms", J. Glob. Optim. 75). With the front sorted by f1 the region below the reference
// and dominated by no front point is m + 1 vertical strips [a_i, b_i) x (-inf, c_i); the
// improvement a point y adds in strip i is (b_i - max(a_i, y1))^+ (c_i - y2)^+, and by
// independence its expectation is (G1(b_i) - G1(a_i)) G2(c_i) with
// G(c) = E[(c - Y)^+] = (c - mean) Phi(u) + sd phi(u), u = (c - mean) / sd. O(m log m).
// Front points not strictly inside the reference box, and dominated ones, are ignored.
// REQUIRES: every point, `reference`, `mean` and `sd` have 2 finite coordinates; sd >= 0.
double ExpectedHypervolumeImprovement2D(const std::vector<std::vector<double>>& front,
                                        const std::vector<double>& reference,
                                        const std::vector<double>& mean,
                                        const std::vector<double>& sd);

// The hypervolume that the point y adds to `front` inside `reference` (exact, any dimension:
// the volume of the box [y, reference] less the hypervolume of the front clipped to it).
// 0 when y is weakly dominated by a front point or not strictly inside the reference box.
double HypervolumeImprovement(const std::vector<std::vector<double>>& front,
                              const std::vector<double>& reference, const std::vector<double>& y);

// Monte Carlo EHVI for any number of objectives: the mean of HypervolumeImprovement over
// y = mean + sd * e for each row e of `standard_normals` (fixed draws, so the estimate is a
// smooth deterministic function of mean and sd that a local optimiser can refine: common random
// numbers). Error about sd(improvement) / sqrt(samples).
// REQUIRES: !standard_normals.empty(), every row of the objectives' size.
double MonteCarloHypervolumeImprovement(const std::vector<std::vector<double>>& front,
                                        const std::vector<double>& reference,
                                        const std::vector<double>& mean,
                                        const std::vector<double>& sd,
                                        const std::vector<std::vector<double>>& standard_normals);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_HYPERVOLUME_IMPROVEMENT_H_
