#include "worker/sim/elements/air_spring_damper_types.h"

#include <cmath>
#include <memory>

#include "worker/sim/elements/digressive_damper.h"
#include "worker/sim/elements/piecewise_spring.h"
#include "worker/sim/elements/polynomial_spring.h"
#include "worker/sim/elements/power_law_damper.h"

namespace sprung::sim {

double Seed002AirUnit::FrontC() { return kFrontCmm * std::pow(1000.0, kFrontN); }
double Seed002AirUnit::RearC() { return kRearCmm * std::pow(1000.0, kRearN); }

void AppendAirSpringDamperTypes(std::vector<ElementType>* types) {
  using S = Seed002AirUnit;
  // Coefficient ranges are wide (seed values +-30 % and far beyond) but finite, so a typo of
  // several orders of magnitude is refused rather than simulated.
  types->push_back(
      {{"polynomial_spring",
        "Cubic spring F = k1 x + k2 x^2 + k3 x^3 (x: extension, F: tension). Default: ref. 002 "
        "front air spring converted from mm to m.",
        {{"k1", "N/m", "linear coefficient (stiffness at zero)", S::kFrontK1, -1.0e8, 1.0e8},
         {"k2", "N/m^2", "quadratic coefficient", S::kFrontK2, -1.0e12, 1.0e12},
         {"k3", "N/m^3", "cubic coefficient", S::kFrontK3, -1.0e15, 1.0e15}}},
       [](std::span<const double> v) {
         return std::make_unique<PolynomialSpring>(v[0], v[1], v[2]);
       }});
  types->push_back(
      {{"piecewise_spring",
        "Linear spring k x on [a, b] with d (x-b)^2 + e (x-b)^3 added above b and "
        "f (x-a)^2 + g (x-a)^3 below a (C1-continuous). Default: ref. 002 rear air spring in SI, "
        "preload F0 absorbed by the static equilibrium.",
        {{"k", "N/m", "linear stiffness", S::kRearK, -1.0e8, 1.0e8},
         {"a", "m", "lower end of the linear range (compression side)", S::kRearA, -1.0, 0.0},
         {"b", "m", "upper end of the linear range (extension side)", S::kRearB, 0.0, 1.0},
         {"d", "N/m^2", "quadratic coefficient above b", S::kRearD, -1.0e12, 1.0e12},
         {"e", "N/m^3", "cubic coefficient above b", S::kRearE, -1.0e15, 1.0e15},
         {"f", "N/m^2", "quadratic coefficient below a", S::kRearF, -1.0e12, 1.0e12},
         {"g", "N/m^3", "cubic coefficient below a", S::kRearG, -1.0e15, 1.0e15}}},
       [](std::span<const double> v) {
         return std::make_unique<PiecewiseSpring>(v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
       }});
  types->push_back(
      {{"power_law_damper",
        "Asymmetric power-law damper F = c [1 + eta sgn(v)] |v|^n, linear below v_eps. "
        "c <= 0 and eta <= -1 (the seed's sign reading) keep it dissipative both ways. Default: "
        "ref. 002 front unit, c converted from mm/s to m/s (c 1000^n).",
        {{"c", "N (s/m)^n", "coefficient (the seed's sign: negative)", S::FrontC(), -1.0e7, 0.0},
         {"eta", "1", "asymmetry coefficient (<= -1)", S::kFrontEta, -1.0e4, -1.0},
         {"n", "1", "velocity exponent", S::kFrontN, 0.1, 2.0},
         {"v_eps", "m/s", "half-width of the linear region about v = 0", S::kVEps, 1.0e-5, 1.0}}},
       [](std::span<const double> v) {
         return std::make_unique<PowerLawDamper>(v[0], v[1], v[2], v[3]);
       }});
  // Defaults: a two-slope reading of the front damper bench table in the multi-island GA cab
  // suspension paper (docs/references.md, 002), knee at its 130 mm/s point: compression
  // 1480 N / 0.13 m/s, then (4600 - 1480) N / 0.52 m/s; rebound 1380 N / 0.13 m/s, then
  // (4400 - 1380) N / 0.52 m/s.
  types->push_back(
      {{"digressive_damper",
        "Piecewise linear damper: low-speed slope up to v_knee, high-speed slope beyond, per "
        "direction (rebound = extension, v > 0).",
        {{"c_low_compression", "N s/m", "compression slope below v_knee", 11400.0, 0.0, 1.0e7},
         {"c_high_compression", "N s/m", "compression slope above v_knee", 6000.0, 0.0, 1.0e7},
         {"c_low_rebound", "N s/m", "rebound slope below v_knee", 10600.0, 0.0, 1.0e7},
         {"c_high_rebound", "N s/m", "rebound slope above v_knee", 5800.0, 0.0, 1.0e7},
         {"v_knee", "m/s", "knee velocity (both directions)", 0.13, 1.0e-4, 10.0}}},
       [](std::span<const double> v) {
         return std::make_unique<DigressiveDamper>(v[0], v[1], v[2], v[3], v[4]);
       }});
}

}  // namespace sprung::sim
