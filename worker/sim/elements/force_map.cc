#include "worker/sim/elements/force_map.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "absl/strings/str_cat.h"

namespace sprung::sim {
namespace {

// Cell index and fraction of `q` on `nodes` evenly spaced nodes over [lo, hi], clamped.
void Locate(double q, double lo, double hi, int nodes, int* cell, double* fraction) {
  const double s = std::clamp((q - lo) / (hi - lo), 0.0, 1.0) * (nodes - 1);
  *cell = std::min(static_cast<int>(s), nodes - 2);
  *fraction = s - *cell;
}

}  // namespace

std::string ForceMap::NodeRole(int i, int j) { return absl::StrCat("f_", i, "_", j); }

void ForceMap::Weights(double x, double v, double x_min, double x_max, double v_min,
                       double v_max, std::array<int, 4>* nodes, std::array<double, 4>* weights) {
  int i = 0, j = 0;
  double a = 0.0, b = 0.0;
  Locate(x, x_min, x_max, kDeflectionNodes, &i, &a);
  Locate(v, v_min, v_max, kRateNodes, &j, &b);
  *nodes = {i * kRateNodes + j, i * kRateNodes + j + 1, (i + 1) * kRateNodes + j,
            (i + 1) * kRateNodes + j + 1};
  *weights = {(1 - a) * (1 - b), (1 - a) * b, a * (1 - b), a * b};
}

ForceMap::ForceMap(double x_min, double x_max, double v_min, double v_max,
                   std::span<const double> force)
    : x_min_(x_min), x_max_(x_max), v_min_(v_min), v_max_(v_max) {
  std::copy(force.begin(), force.end(), force_.begin());
}

double ForceMap::Force(double x, double v, const double* state) const {
  std::array<int, 4> nodes;
  std::array<double, 4> weights;
  Weights(x, v, x_min_, x_max_, v_min_, v_max_, &nodes, &weights);
  double f = 0.0;
  for (int n = 0; n < 4; ++n) f += weights[n] * force_[nodes[n]];
  return f;
}

Linearisation ForceMap::Linearise() const {
  // Central slopes through the surface at (0, 0), within the grid.
  const double hx = 1e-3 * (x_max_ - x_min_), hv = 1e-3 * (v_max_ - v_min_);
  return {(Force(hx, 0.0, nullptr) - Force(-hx, 0.0, nullptr)) / (2 * hx),
          (Force(0.0, hv, nullptr) - Force(0.0, -hv, nullptr)) / (2 * hv)};
}

void AddForceMapType(std::vector<ElementType>* types) {
  TypeInfo info{"force_map",
                absl::StrCat("Non-parametric force F(x, v), bilinear between node values f_i_j "
                             "on a ", ForceMap::kDeflectionNodes, " x ", ForceMap::kRateNodes,
                             " grid over [x_min, x_max] x [v_min, v_max], held beyond it."),
                {{"x_min", "m", "lowest deflection node", -0.05, -10.0, 10.0},
                 {"x_max", "m", "highest deflection node", 0.05, -10.0, 10.0},
                 {"v_min", "m/s", "lowest rate node", -1.0, -100.0, 100.0},
                 {"v_max", "m/s", "highest rate node", 1.0, -100.0, 100.0}}};
  for (int i = 0; i < ForceMap::kDeflectionNodes; ++i) {
    for (int j = 0; j < ForceMap::kRateNodes; ++j) {
      info.parameters.push_back({ForceMap::NodeRole(i, j), "N",
                                 absl::StrCat("force at deflection node ", i, ", rate node ", j),
                                 0.0, -1.0e8, 1.0e8});
    }
  }
  types->push_back(
      {info, [](std::span<const double> p) -> std::unique_ptr<ForceElement> {
         // An empty range would divide by zero: widen it to a hair around its value.
         const double x_max = p[1] > p[0] ? p[1] : p[0] + 1e-9;
         const double v_max = p[3] > p[2] ? p[3] : p[2] + 1e-9;
         return std::make_unique<ForceMap>(p[0], x_max, p[2], v_max, p.subspan(4));
       }});
}

}  // namespace sprung::sim
