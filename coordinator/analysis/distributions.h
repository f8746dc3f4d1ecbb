// Tail probabilities for the t and F tests of a regression, through boost/math (header-only)
// so no hand-written incomplete beta function is needed. Pure functions; thread-safe.
#ifndef SPRUNG_COORDINATOR_ANALYSIS_DISTRIBUTIONS_H_
#define SPRUNG_COORDINATOR_ANALYSIS_DISTRIBUTIONS_H_

namespace sprung::analysis {

// P(|T| >= |t|) for Student's t with `df` degrees of freedom. NaN when df < 1 or t is NaN;
// 0 for infinite t.
double StudentTwoSidedP(double t, int df);

// The t quantile of probability `p` (e.g. 0.975 for a two-sided 5 % line). NaN when df < 1
// or p is outside (0, 1).
double StudentQuantile(double p, int df);

// P(F >= f) for the F distribution with (df1, df2) degrees of freedom. NaN when a df < 1 or
// f is NaN or negative; 0 for infinite f.
double FisherUpperP(double f, int df1, int df2);

}  // namespace sprung::analysis

#endif  // SPRUNG_COORDINATOR_ANALYSIS_DISTRIBUTIONS_H_
