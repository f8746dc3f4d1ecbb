#include "worker/sim/metrics/window.h"

#include <algorithm>
#include <cmath>

namespace sprung::sim {
namespace {

// Smallest k with k >= t * fs, allowing for rounding in the product.
std::size_t FirstIndexAtOrAfter(double t, double sample_rate) {
  const double k = t * sample_rate;
  const double snapped = std::ceil(k - 1e-9 * std::max(1.0, std::abs(k)));
  return snapped <= 0.0 ? 0 : static_cast<std::size_t>(snapped);
}

}  // namespace

SampleRange WindowSamples(std::size_t n, double sample_rate, double t_start, double t_end) {
  if (!HasWindow(t_start, t_end)) return {0, n};
  SampleRange range;
  range.begin = std::min(n, FirstIndexAtOrAfter(t_start, sample_rate));
  range.end = t_end > 0.0 ? std::min(n, FirstIndexAtOrAfter(t_end, sample_rate)) : n;
  return range;
}

}  // namespace sprung::sim
