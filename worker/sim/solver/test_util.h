// Test helpers for the solver tests: analytic inputs and model construction from specs.
#ifndef SPRUNG_WORKER_SIM_SOLVER_TEST_UTIL_H_
#define SPRUNG_WORKER_SIM_SOLVER_TEST_UTIL_H_

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "worker/sim/excitation/excitation.h"
#include "worker/sim/models/compiled_model.h"

namespace sprung::sim::testing {

// u = a sin(w t) for every t.
class TestSine final : public Excitation {
 public:
  TestSine(double amplitude, double omega) : a_(amplitude), w_(omega) {}
  double Displacement(double t) const override { return a_ * std::sin(w_ * t); }
  double Velocity(double t) const override { return a_ * w_ * std::cos(w_ * t); }

 private:
  double a_, w_;
};

// u = h for t >= 0, an ideal step (no velocity impulse).
class TestStep final : public Excitation {
 public:
  explicit TestStep(double height) : h_(height) {}
  double Displacement(double t) const override { return t >= 0.0 ? h_ : 0.0; }
  double Velocity(double) const override { return 0.0; }

 private:
  double h_;
};

inline ModelSpec Spec(std::string topology) {
  ModelSpec spec;
  spec.topology = std::move(topology);
  return spec;
}

// The model of `spec` with `overrides`; aborts the test binary on a bad spec.
std::unique_ptr<DynamicModel> BuildModel(const ModelSpec& spec,
                                         const std::map<std::string, double>& overrides = {});

// The closed-form steady-state body displacement of the quarter car at its defaults (from the
// sports car TOPSIS paper, docs/references.md, 004) on the road u = amplitude sin(omega t): the 2x2
// complex system of
//   ms xb'' = -ks (xb - xw) - cs (xb' - xw')
//   mu xw'' =  ks (xb - xw) + cs (xb' - xw') - kt (xw - zr) - ct (xw' - zr').
double QuarterCarSteadyBody(double amplitude, double omega, double t);
// Its amplitude.
double QuarterCarSteadyBodyAmplitude(double amplitude, double omega);

// The quarter car whose suspension also carries a bump stop of stiffness k (N/m) after a 2 cm
// compression clearance (rebound disabled): the solver tests' contact case.
std::unique_ptr<DynamicModel> QuarterCarWithStop(double k);

// Worst |a_i - b_i| over the samples, relative to b's peak |b_i|.
double WorstRelative(const std::vector<double>& a, const std::vector<double>& b);

// The index of output `name` of built-in `topology` (a test failure, and 0, when unknown).
int OutputIndex(const std::string& topology, const std::string& name);

}  // namespace sprung::sim::testing

#endif  // SPRUNG_WORKER_SIM_SOLVER_TEST_UTIL_H_
