// Pareto ranking shared by the population algorithms: Deb's constrained domination, fast
// non-dominated sorting and crowding distance (Deb et al., "A fast and elitist multiobjective
// genetic algorithm: NSGA-II", IEEE TEC 6(2), 2002). Pure functions; thread-compatible.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_PARETO_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_PARETO_H_

#include <cstdint>
#include <vector>

#include "coordinator/algorithms/algorithm.h"

namespace sprung::coordinator {

// One evaluated design as the population algorithms hold it.
struct Individual {
  int64_t id = -1;
  int island = 0;
  std::vector<double> x;
  bool ok = false;                 // false: failed evaluation (or non-finite result)
  std::vector<double> objectives;  // num_objectives values when ok
  std::vector<double> violations;  // num_constraints values >= 0 when ok
  double total_violation = 0.0;    // derived: sum of violations; 0 means feasible
};

// True when a is at least as good as b in every objective and better in one.
// REQUIRES: a.size() == b.size().
bool ParetoDominates(const std::vector<double>& a, const std::vector<double>& b);

// The objective vectors of `points` dominated by no other (duplicates all kept), in their
// order. O(M N^2).
std::vector<std::vector<double>> NonDominated(const std::vector<std::vector<double>>& points);

// Deb's constrained domination: a successful evaluation beats a failed one; a feasible one
// beats an infeasible one; of two infeasible ones the lower total violation wins; of two
// feasible ones Pareto domination decides. Failed evaluations never dominate each other.
bool ConstrainedDominates(const Individual& a, const Individual& b);

// Fronts of indices into `population`, best first; each front in increasing index order.
// O(M N^2) as in Deb 2002.
std::vector<std::vector<int>> NonDominatedSort(const std::vector<Individual>& population);

// Crowding distance of each member of `front` (same order). Boundary points of every
// objective get +infinity; objectives whose range over the front is zero contribute nothing.
// Failed members get 0 (they have no objectives to crowd).
std::vector<double> CrowdingDistance(const std::vector<Individual>& population,
                                     const std::vector<int>& front);

// Rank (front number from 0) and crowding distance of every member, as NSGA-II's crowded
// comparison uses them.
struct RankAndCrowding {
  std::vector<int> rank;
  std::vector<double> crowding;
};
RankAndCrowding ComputeRankAndCrowding(const std::vector<Individual>& population);

// The non-dominated members of `feasible` as Algorithm::Front() reports them, in increasing id
// order. REQUIRES: every member ok and feasible (total_violation 0).
std::vector<FrontMember> NonDominatedFront(const std::vector<Individual>& feasible);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_PARETO_H_
