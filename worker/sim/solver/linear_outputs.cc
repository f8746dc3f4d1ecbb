#include "worker/sim/solver/linear_outputs.h"

#include <algorithm>
#include <cmath>

#include "Eigen/Core"

namespace sprung::sim {
namespace {

// The requested outputs at w = [z; u; ud] (packed in one vector).
void OutputsAt(ModelRhs& rhs, std::span<const int> outputs, int states,
               const std::vector<double>& w, double* out) {
  const std::vector<double>& all =
      rhs.Outputs(0.0, w.data(), w.data() + states, w.data() + states + rhs.num_inputs());
  for (size_t k = 0; k < outputs.size(); ++k) out[k] = all[outputs[k]];
}

}  // namespace

std::optional<LinearOutputs> LinearOutputs::Probe(ModelRhs& rhs, std::span<const int> outputs) {
  if (rhs.has_element_states()) return std::nullopt;
  const int states = rhs.size(), inputs = rhs.num_inputs();
  const int cols = states + 2 * inputs;
  const int rows = static_cast<int>(outputs.size());
  LinearOutputs lo(states, inputs, rows);
  lo.offset_.resize(rows);
  lo.matrix_.assign(static_cast<size_t>(rows) * cols, 0.0);
  std::vector<double> w(cols, 0.0), column(rows);
  OutputsAt(rhs, outputs, states, w, lo.offset_.data());
  for (int j = 0; j < cols; ++j) {
    w[j] = 1.0;
    OutputsAt(rhs, outputs, states, w, column.data());
    w[j] = 0.0;
    for (int k = 0; k < rows; ++k) lo.matrix_[j * rows + k] = column[k] - lo.offset_[k];
  }
  // A generic point: distinct, irrational-looking values of both signs.
  for (int j = 0; j < cols; ++j) w[j] = (j % 2 == 0 ? 1.0 : -1.0) * (0.3 + 0.173 * j);
  OutputsAt(rhs, outputs, states, w, column.data());
  for (int k = 0; k < rows; ++k) {
    double predicted = lo.offset_[k], size = std::abs(lo.offset_[k]);
    for (int j = 0; j < cols; ++j) {
      predicted += lo.matrix_[j * rows + k] * w[j];
      size += std::abs(lo.matrix_[j * rows + k] * w[j]);
    }
    if (!(std::abs(column[k] - predicted) <= 1e-9 * size + 1e-300)) return std::nullopt;
  }
  lo.w_.resize(cols);
  return lo;
}

void LinearOutputs::Evaluate(const double* z, const double* u, const double* ud, double* out) {
  std::copy(z, z + states_, w_.begin());
  std::copy(u, u + inputs_, w_.begin() + states_);
  std::copy(ud, ud + inputs_, w_.begin() + states_ + inputs_);
  // out never aliases the matrix; saying so lets the compiler keep the sums in registers.
  double* __restrict sums = out;
  std::copy(offset_.begin(), offset_.end(), sums);
  const double* __restrict column = matrix_.data();
  for (const double wj : w_) {
    for (int k = 0; k < outputs_; ++k) sums[k] += column[k] * wj;
    column += outputs_;
  }
}

void LinearOutputs::AppendBlock(const double* w, std::int64_t stride, std::int64_t count,
                                std::vector<std::vector<double>>* records) {
  const int cols = columns();
  block_.resize(static_cast<size_t>(count));
  // Four samples at a time in registers (Eigen's fixed-size arrays, SIMD whatever the
  // optimisation level) while the columns are summed, then stored once; element by element
  // the same products and sums, in the same order, as Evaluate's.
  using Chunk = Eigen::Array<double, 4, 1>;
  for (int k = 0; k < outputs_; ++k) {
    const double* c = matrix_.data() + k;  // C(k, j) at c[j * outputs_]
    std::int64_t i = 0;
    for (; i + 4 <= count; i += 4) {
      Chunk sums = Chunk::Constant(offset_[k]);
      for (int j = 0; j < cols; ++j) {
        sums += c[j * outputs_] * Eigen::Map<const Chunk>(w + j * stride + i);
      }
      Eigen::Map<Chunk> out(block_.data() + i);
      out = sums;
    }
    for (; i < count; ++i) {
      double sum = offset_[k];
      for (int j = 0; j < cols; ++j) sum += c[j * outputs_] * w[j * stride + i];
      block_[i] = sum;
    }
    std::vector<double>& record = (*records)[k];
    record.insert(record.end(), block_.begin(), block_.end());
  }
}

}  // namespace sprung::sim
