#include "worker/sim/solver/input_grid.h"

namespace sprung::sim {
namespace {

struct Layout {
  int end, mid, next, stride;
};

Layout GridLayout(int inputs, bool midpoints, bool rates_jump) {
  Layout l{0, 0, 0, 2 * inputs};
  if (midpoints) {
    l.mid = l.stride;
    l.stride += 2 * inputs;
  }
  if (rates_jump) {
    l.next = l.stride;
    l.stride += 2 * inputs;
  }
  return l;
}

}  // namespace

std::size_t InputGrid::Bytes(int inputs, std::int64_t steps, bool midpoints, bool rates_jump) {
  const Layout l = GridLayout(inputs, midpoints, rates_jump);
  return static_cast<std::size_t>(steps) * static_cast<std::size_t>(l.stride) * sizeof(double);
}

InputGrid::InputGrid(const ModelRhs& rhs, double h, std::int64_t steps, bool midpoints)
    : h_(h), steps_(steps), ni_(rhs.num_inputs()) {
  const Layout l = GridLayout(ni_, midpoints, rhs.rates_jump());
  end_ = l.end;
  mid_ = midpoints ? l.mid : l.end;
  next_ = rhs.rates_jump() ? l.next : l.end;
  stride_ = l.stride;
  values_.resize(static_cast<std::size_t>(steps) * stride_);
  for (std::int64_t i = 0; i < steps; ++i) {
    double* block = values_.data() + i * stride_;
    // The times exactly as the fixed-step loop forms them.
    const double t = static_cast<double>(i) * h;
    if (midpoints) rhs.Inputs(t + 0.5 * h, block + mid_, block + mid_ + ni_);
    if (rhs.rates_jump()) {
      rhs.InputsBefore(t + h, block + end_, block + end_ + ni_);
      rhs.Inputs(t + h, block + next_, block + next_ + ni_);
    } else {
      rhs.Inputs(t + h, block + end_, block + end_ + ni_);
    }
  }
}

std::shared_ptr<const InputGrid> InputGridCache::Get(const ModelRhs& rhs, double h,
                                                     std::int64_t steps, bool midpoints) {
  const std::span<const ChannelDrive> drives = rhs.drives();
  auto same_drives = [&](const std::vector<ChannelDrive>& kept) {
    if (kept.size() != drives.size()) return false;
    for (size_t j = 0; j < kept.size(); ++j) {
      if (kept[j].excitation != drives[j].excitation || kept[j].delay != drives[j].delay) {
        return false;
      }
    }
    return true;
  };
  std::lock_guard<std::mutex> lock(mutex_);
  for (const Entry& e : entries_) {
    if (e.h == h && e.steps == steps && e.midpoints == midpoints && same_drives(e.drives)) {
      return e.grid;
    }
  }
  const std::size_t bytes = InputGrid::Bytes(rhs.num_inputs(), steps, midpoints, rhs.rates_jump());
  if (bytes > max_bytes_ - bytes_) return nullptr;
  // Built under the lock: the plan's other runs need this same grid and would wait anyway.
  auto grid = std::make_shared<const InputGrid>(rhs, h, steps, midpoints);
  bytes_ += bytes;
  entries_.push_back({std::vector<ChannelDrive>(drives.begin(), drives.end()), h, steps, midpoints,
                      grid});
  return grid;
}

}  // namespace sprung::sim
