// Registry entries of the air spring-damper force laws (the multi-island GA cab suspension paper,
// docs/references.md, 002) and the digressive damper: polynomial_spring, piecewise_spring,
// power_law_damper, digressive_damper. Kept apart from element_registry.cc so that file only lists
// where each family comes from.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_AIR_SPRING_DAMPER_TYPES_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_AIR_SPRING_DAMPER_TYPES_H_

#include <vector>

#include "worker/sim/elements/element_registry.h"

namespace sprung::sim {

// The air unit of the multi-island GA cab suspension paper (docs/references.md, 002) in SI (fitted
// there with x in mm, v in mm/s, F in N).
struct Seed002AirUnit {
  // Front spring F = A x + B x^2 + C x^3: A = 2.829 N/mm, B = -1.35 N/mm^2, C = 0.1267 N/mm^3.
  static constexpr double kFrontK1 = 2.829e3;   // N/m
  static constexpr double kFrontK2 = -1.35e6;   // N/m^2
  static constexpr double kFrontK3 = 0.1267e9;  // N/m^3
  // Rear spring: k = 33.37 N/mm, a = -20 mm, b = 20 mm, d = -80.75 N/mm^2, e = 15.43 N/mm^3,
  // f = 14.37 N/mm^2, g = 2.896 N/mm^3 (F0 = -108.4 N dropped: see piecewise_spring.h).
  static constexpr double kRearK = 33.37e3;   // N/m
  static constexpr double kRearA = -0.020;    // m
  static constexpr double kRearB = 0.020;     // m
  static constexpr double kRearD = -80.75e6;  // N/m^2
  static constexpr double kRearE = 15.43e9;   // N/m^3
  static constexpr double kRearF = 14.37e6;   // N/m^2
  static constexpr double kRearG = 2.896e9;   // N/m^3
  // Dampers F = c [1 + eta sgn v] |v|^n, c in N (mm/s)^-n in the seed.
  static constexpr double kFrontCmm = -0.2667;
  static constexpr double kFrontEta = -139.0;
  static constexpr double kFrontN = 0.7453;
  static constexpr double kRearCmm = -30.98;
  static constexpr double kRearEta = -4.269;
  static constexpr double kRearN = 0.4626;
  // Default linear region of the power-law dampers (m/s): a fifth of the seed's slowest bench
  // point (50 mm/s), so the fitted law holds over the whole bench range.
  static constexpr double kVEps = 0.01;

  // c in N (s/m)^n: F = c (1000 v)^n = (c 1000^n) v^n.
  static double FrontC();
  static double RearC();
};

// Appends the four types, in catalogue order.
void AppendAirSpringDamperTypes(std::vector<ElementType>* types);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_AIR_SPRING_DAMPER_TYPES_H_
