// Acquisition functions of a Gaussian posterior N(mean, sd^2), all for minimisation, computed
// in log space so that products (expected improvement times the probability of feasibility of
// every constraint) become sums and nothing underflows far from the incumbent. Pure functions;
// thread-safe.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_ACQUISITION_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_ACQUISITION_H_

namespace sprung::coordinator {

// log h(z) with h(z) = phi(z) + z Phi(z), the standardised expected improvement
// (EI = sd h((best - mean) / sd); Jones, Schonlau and Welch 1998). Following Ament et al. 2023
// ("Unexpected improvements to expected improvement", NeurIPS), h is never formed where it
// cancels: above z = -10 it is evaluated directly (erfc keeps Phi's relative accuracy, and the
// cancellation of phi against z Phi costs at most log10(z^2) = 2 digits there); below, by the
// asymptotic (Mills-ratio) series h(z) = phi(z) / z^2 (1 - 3/z^2 + 15/z^4 - ...), whose
// truncation error at |z| >= 10 is below 1e-15. Finite and increasing for every finite z.
double LogH(double z);

// log EI for minimisation: log(sd) + LogH((best - mean) / sd). With sd == 0 (or too small to
// divide by), log(max(best - mean, 0)), so -infinity when there is no improvement.
double LogExpectedImprovement(double mean, double sd, double best);

// The closed form EI = (best - mean) Phi(z) + sd phi(z), z = (best - mean) / sd. Underflows to 0
// far from the incumbent; kept as the reference LogExpectedImprovement is tested against.
double ExpectedImprovement(double mean, double sd, double best);

// log Phi(z), accurate (relative) for every z: erfc down to z = -20, the asymptotic series
// log phi(z) - log|z| + log(1 - 1/z^2 + 3/z^4 - ...) below.
double LogNormalCdf(double z);

// log P(v <= 0) for a constraint violation modelled as N(mean, sd^2) (Gardner et al. 2014,
// Gelbart et al. 2014). With sd == 0: 0 if mean <= 0, else -infinity.
double LogProbabilityOfFeasibility(double mean, double sd);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_ACQUISITION_H_
