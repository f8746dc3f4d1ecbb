// A monotone damping law shared by the Maxwell element and the damper of series_damper_mount:
//
//     F(v) = scale * [ c v + cp (1 + eta sgn v) |v|^n sgn v ]
//
// a linear part c (N s/m) plus an asymmetric power law (the multi-island GA cab suspension paper,
// docs/references.md, 002; eta > 0 makes extension, i.e. rebound, harder than compression). That
// paper prints its fits as c' [1 + eta' sgn v] |v|^n with |eta'| > 1, which is this form with
// cp = c' eta' and eta = 1 / eta'. With c > 0, cp >= 0 and |eta| < 1 the law is strictly increasing
// (slope >= scale c), so it has an inverse: Velocity(F) is what makes a damper in series with a
// spring an ODE. Value type; thread-safe.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_DAMPER_LAW_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_DAMPER_LAW_H_

namespace sprung::sim {

struct DamperLaw {
  double c = 0.0;      // N s/m, linear part; > 0 for an invertible law with a bounded rate
  double cp = 0.0;     // N (s/m)^n, power-law coefficient
  double eta = 0.0;    // asymmetry, |eta| < 1
  double n = 1.0;      // power-law exponent, > 0
  double scale = 1.0;  // the damping-curve factor Fd of Kaldas et al. (docs/references.md, 000)

  // Force at extension rate v (N, tension positive).
  double Force(double v) const;

  // The v with Force(v) == force, to a relative 1e-14 (safeguarded Newton on a bracket).
  // REQUIRES: scale * c > 0.
  double Velocity(double force) const;

  // Equivalent linear damping for modal analysis and step selection: the slope at v = 0 for
  // n == 1; otherwise (where the tangent at 0 is infinite or zero) the mean secant at 0.1 m/s.
  double LinearDamping() const;

  // The smallest slope dF/dv for |v| <= 2 m/s (beyond any road-vehicle damper speed); it sets
  // how stiff a spring in series with this damper makes the node equation (rate = k / slope).
  double MinSlope() const;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_DAMPER_LAW_H_
