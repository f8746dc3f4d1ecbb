#include "worker/sim/elements/identification_elements.h"

#include <memory>

namespace sprung::sim {

void AddIdentificationElementTypes(std::vector<ElementType>* types) {
  types->push_back(
      {{"asymmetric_damper",
        "Asymmetric damping term F = d |v| (smoothed d v tanh(v / v_eps)): with a linear damper "
        "c the connection damps c + d in rebound and c - d in compression.",
        {{"d", "N s/m", "asymmetry (rebound minus compression damping, halved)", 0.0, -1.0e7,
          1.0e7},
         {"v_eps", "m/s", "velocity of the smoothing band", 1.0e-3, 1.0e-9, 10.0}}},
       [](std::span<const double> p) { return std::make_unique<AsymmetricDamper>(p[0], p[1]); }});
  types->push_back(
      {{"power_damper",
        "Symmetric power-law damping F = cp |v|^n sgn v, linear below v_eps.",
        {{"cp", "N (s/m)^n", "coefficient", 0.0, -1.0e8, 1.0e8},
         {"n", "-", "velocity exponent", 1.0, 0.05, 4.0},
         {"v_eps", "m/s", "end of the linear band at zero velocity", 1.0e-3, 1.0e-9, 10.0}}},
       [](std::span<const double> p) { return std::make_unique<PowerDamper>(p[0], p[1], p[2]); }});
  types->push_back(
      {{"reference_stop",
        "Compression stop F = -f_ref ((-x - gap) / delta_ref)^p beyond the gap (bump_stop with "
        "k = f_ref / delta_ref^p).",
        {{"gap", "m", "clearance in compression (x < 0)", 0.05, 0.0, 10.0},
         {"f_ref", "N", "force at an overlap of delta_ref", 1000.0, 0.0, 1.0e8},
         {"delta_ref", "m", "reference overlap", 0.01, 1.0e-6, 1.0},
         {"exponent", "-", "progression (1: linear)", 2.0, 1.0, 5.0}}},
       [](std::span<const double> p) {
         return std::make_unique<ReferenceStop>(p[0], p[1], p[2], p[3]);
       }});
}

}  // namespace sprung::sim
