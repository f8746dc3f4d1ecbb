// The outputs of a linear model as one matrix. Under exact steps (linear_step.h) every output
// of the model (a point's motion, a connection's deflection, rate or force, sums and scales of
// those) is linear in w = [z; u; u'], z = [q; q'], so the recorded outputs are
//
//     out = d + C w,
//
// one small dense product per sample instead of the model's general Outputs (which finds the
// accelerations and every connection's force, and writes every output, for each sample).
// C and d are found by probing the model's Outputs at w = 0 and at each unit vector, then
// checked at one generic point: an output that is not linear there keeps the general path.
#ifndef SPRUNG_WORKER_SIM_SOLVER_LINEAR_OUTPUTS_H_
#define SPRUNG_WORKER_SIM_SOLVER_LINEAR_OUTPUTS_H_

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "worker/sim/solver/model_rhs.h"

namespace sprung::sim {

class LinearOutputs {
 public:
  // C and d for outputs[k] (indices into the model's outputs), or nullopt when the check
  // point disagrees beyond rounding (1e-9 of the terms' size) or the model has element states.
  static std::optional<LinearOutputs> Probe(ModelRhs& rhs, std::span<const int> outputs);

  // out[k] = d_k + sum_j C_kj w_j for the state z (size 2n) and inputs u, ud (ni each).
  // Does not allocate; not thread-safe (one instance per run).
  void Evaluate(const double* z, const double* u, const double* ud, double* out);

  // Many samples at once: w holds `count` samples of [z; u; u'] column by column, entry j of
  // sample i at w[j * stride + i] (stride >= count); appends output k's values to
  // (*records)[k]. The same sums in the same order as Evaluate, so the same values, in loops
  // that run over the samples and vectorise. Not thread-safe.
  void AppendBlock(const double* w, std::int64_t stride, std::int64_t count,
                   std::vector<std::vector<double>>* records);
  int columns() const { return states_ + 2 * inputs_; }

 private:
  LinearOutputs(int states, int inputs, int outputs)
      : states_(states), inputs_(inputs), outputs_(outputs) {}
  int states_, inputs_, outputs_;
  std::vector<double> offset_;  // d
  // C column-major (outputs_ values per column, states_ + 2 inputs_ columns), so that the
  // product's inner loop runs over the outputs and vectorises.
  std::vector<double> matrix_;
  std::vector<double> w_;  // [z; u; u'] of the sample being evaluated
  std::vector<double> block_;  // one output of AppendBlock's samples
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_SOLVER_LINEAR_OUTPUTS_H_
