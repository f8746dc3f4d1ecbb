// The samples of a record that fall in a metric's time window [t_start, t_end). Internal to
// worker/sim/metrics; pure functions.
#ifndef SPRUNG_WORKER_SIM_METRICS_WINDOW_H_
#define SPRUNG_WORKER_SIM_METRICS_WINDOW_H_

#include <cstddef>

namespace sprung::sim {

struct SampleRange {
  std::size_t begin = 0;  // first sample index in the window
  std::size_t end = 0;    // one past the last
  std::size_t size() const { return end > begin ? end - begin : 0; }
};

// Whether a window is set: t_end == 0 means "to the end of the record", so t_start = t_end = 0
// is the whole record.
inline bool HasWindow(double t_start, double t_end) { return t_start != 0.0 || t_end != 0.0; }

// Indices k of n samples at k / sample_rate with t_start <= k / sample_rate < t_end (t_end 0:
// no upper limit). Times within 1e-9 of a sample instant count as that instant, so a window
// [0.5, 1.0) at 10 Hz is samples 5..9 despite rounding in 0.5 * 10. REQUIRES: sample_rate > 0
// when a window is set.
SampleRange WindowSamples(std::size_t n, double sample_rate, double t_start, double t_end);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_METRICS_WINDOW_H_
