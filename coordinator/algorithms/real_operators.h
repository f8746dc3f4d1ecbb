// Real-coded variation operators of NSGA-II: simulated binary crossover (SBX; Deb and Agrawal,
// Complex Systems 9, 1995) and polynomial mutation (Deb and Goyal, 1996), both in their
// bounded forms, which keep children inside [lower, upper] by shaping the distribution
// rather than by clipping it. They work on the variables' effective ranges; callers repair
// integer and level variables afterwards. Pure given the Random; thread-compatible.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_REAL_OPERATORS_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_REAL_OPERATORS_H_

#include <vector>

#include "coordinator/algorithms/algorithm.h"
#include "common/random.h"

namespace sprung::coordinator {

// With probability `probability` crosses a and b in place: each variable, with probability
// 1/2 and when the parents differ, gets two children spread with distribution index `eta`
// (larger: children closer to the parents), randomly swapped between a and b.
// REQUIRES: a, b and variables have the same size and a, b lie inside the bounds.
void SimulatedBinaryCrossover(const std::vector<Variable>& variables, double probability,
                              double eta, Random& rng, std::vector<double>& a,
                              std::vector<double>& b);

// Mutates each variable of x independently with probability `probability`, perturbing it
// with the bounded polynomial distribution of index `eta`.
void PolynomialMutation(const std::vector<Variable>& variables, double probability, double eta,
                        Random& rng, std::vector<double>& x);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_REAL_OPERATORS_H_
