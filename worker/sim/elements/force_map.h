// force_map: a non-parametric force F(x, v) at a connection, bilinear between its values at a
// grid of kDeflectionNodes x kRateNodes nodes evenly spanning [x_min, x_max] x [v_min, v_max]
// and held at the edge values beyond. It is the Masri-Caughey restoring-force surface as an
// element: the identification engine fits its node values to the residual a fitted model
// leaves (coordinator/identification/residual_structure.h), which tells how much any force at
// the connection could still explain and where in (x, v) it acts. Memoryless; immutable;
// thread-safe.
//
// Roles: x_min, x_max (m), v_min, v_max (m/s), then f_<i>_<j> (N) for deflection node i and
// rate node j, i fastest-varying last: f_0_0, f_0_1, ..., f_8_6.
#ifndef SPRUNG_WORKER_SIM_ELEMENTS_FORCE_MAP_H_
#define SPRUNG_WORKER_SIM_ELEMENTS_FORCE_MAP_H_

#include <array>
#include <span>
#include <string>
#include <vector>

#include "worker/sim/elements/element.h"
#include "worker/sim/elements/element_registry.h"

namespace sprung::sim {

class ForceMap final : public ForceElement {
 public:
  static constexpr int kDeflectionNodes = 9;
  static constexpr int kRateNodes = 7;
  static constexpr int kNodes = kDeflectionNodes * kRateNodes;

  // The role of node (i, j): "f_<i>_<j>".
  static std::string NodeRole(int i, int j);
  // Bilinear weights of the four nodes around (x, v) within the grid: writes their flat
  // indices i * kRateNodes + j and weights (summing to 1).
  static void Weights(double x, double v, double x_min, double x_max, double v_min,
                      double v_max, std::array<int, 4>* nodes, std::array<double, 4>* weights);

  // REQUIRES: x_max > x_min, v_max > v_min, force.size() == kNodes.
  ForceMap(double x_min, double x_max, double v_min, double v_max, std::span<const double> force);
  double Force(double x, double v, const double* state) const override;
  // The slopes of the surface in the cell at (0, 0).
  Linearisation Linearise() const override;

 private:
  double x_min_, x_max_, v_min_, v_max_;
  std::array<double, kNodes> force_;
};

// Registers force_map.
void AddForceMapType(std::vector<ElementType>* types);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_ELEMENTS_FORCE_MAP_H_
