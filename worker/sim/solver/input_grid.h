// The inputs of a fixed-step run (RK4 or exact steps) sampled once on its step grid, so that the
// candidates of one plan, which share their excitations and usually their step, do not each
// evaluate the road again: a run reads two or four numbers per step instead of interpolating
// the road's grid (about a fifth of the quarter car's evaluation; docs/performance.md).
//
// The grid holds exactly what the fixed-step loop would sample itself, at the same times
// computed the same way (a step i of h starts at t = i h, ends at t + h, its midpoint is
// t + h / 2), so a run with a grid is bit-identical to one without.
#ifndef SPRUNG_WORKER_SIM_SOLVER_INPUT_GRID_H_
#define SPRUNG_WORKER_SIM_SOLVER_INPUT_GRID_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "worker/sim/solver/model_rhs.h"
#include "worker/sim/solver/solver.h"

namespace sprung::sim {

class InputGrid {
 public:
  // Samples `steps` steps of h under rhs's drives; with `midpoints`, also each step's middle
  // (RK4's second and third stages).
  InputGrid(const ModelRhs& rhs, double h, std::int64_t steps, bool midpoints);

  // Bytes a grid of these dimensions holds, to decide before building it.
  static std::size_t Bytes(int inputs, std::int64_t steps, bool midpoints, bool rates_jump);

  // The inputs u and rates ud (num_inputs values each) at step i's end (the left limits where
  // rates jump), at its midpoint, and at the start of step i + 1 (after a jump there).
  const double* end_u(std::int64_t i) const { return Block(i) + end_; }
  const double* end_ud(std::int64_t i) const { return Block(i) + end_ + ni_; }
  const double* mid_u(std::int64_t i) const { return Block(i) + mid_; }
  const double* mid_ud(std::int64_t i) const { return Block(i) + mid_ + ni_; }
  const double* next_u(std::int64_t i) const { return Block(i) + next_; }
  const double* next_ud(std::int64_t i) const { return Block(i) + next_ + ni_; }

  double h() const { return h_; }
  std::int64_t steps() const { return steps_; }
  bool midpoints() const { return mid_ != end_; }

 private:
  const double* Block(std::int64_t i) const { return values_.data() + i * stride_; }

  double h_;
  std::int64_t steps_;
  int ni_;
  // Offsets within a step's block: end, mid (== end without midpoints), next (== end when
  // rates do not jump); stride_ values per step.
  int end_ = 0, mid_ = 0, next_ = 0, stride_ = 0;
  std::vector<double> values_;
};

// Grids shared by the runs of one plan (thread-safe). A grid is keyed by the drives (each
// channel's excitation and delay), the step, the step count and whether it has midpoints.
// Grids are kept until the cache is destroyed, up to max_bytes in all; a run whose grid does
// not fit samples its inputs itself, as it would without a cache.
class InputGridCache {
 public:
  // 64 MiB: a 10 s record's RK4 grid of two inputs at 1e-4 s is 6.4 MB, its exact grid 0.6 MB.
  static constexpr std::size_t kDefaultMaxBytes = std::size_t{64} << 20;
  explicit InputGridCache(std::size_t max_bytes = kDefaultMaxBytes) : max_bytes_(max_bytes) {}

  // The grid for rhs's drives, or nullptr when it would exceed the bound.
  std::shared_ptr<const InputGrid> Get(const ModelRhs& rhs, double h, std::int64_t steps,
                                       bool midpoints);

 private:
  struct Entry {
    std::vector<ChannelDrive> drives;
    double h;
    std::int64_t steps;
    bool midpoints;
    std::shared_ptr<const InputGrid> grid;
  };
  const std::size_t max_bytes_;
  std::mutex mutex_;
  std::size_t bytes_ = 0;      // GUARDED_BY(mutex_)
  std::vector<Entry> entries_;  // GUARDED_BY(mutex_); a few per plan: a linear search
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_SOLVER_INPUT_GRID_H_
