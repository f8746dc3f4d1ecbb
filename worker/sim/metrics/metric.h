// Metrics: numbers computed from one sampled output (RMS, max |x|, peak-to-peak, Welch PSD
// band integral, ...). Pure functions; thread-safe.
#ifndef SPRUNG_WORKER_SIM_METRICS_METRIC_H_
#define SPRUNG_WORKER_SIM_METRICS_METRIC_H_

#include <span>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "worker/sim/catalogue.h"
#include "worker/sim/spec.h"

namespace sprung::sim {

// Checks a metric's kind and settings (band inside (0, Nyquist], window order) before any
// simulation; `field` prefixes messages (e.g. "metrics[2]").
absl::Status ValidateMetric(const MetricSpec& spec, double sample_rate, double duration,
                            std::string_view field);

// Computes the metric over `samples` taken at `sample_rate` Hz (sample k at k / sample_rate),
// restricted to [t_start, t_end) when a window is set.
absl::StatusOr<double> ComputeMetric(const MetricSpec& spec, std::span<const double> samples,
                                     double sample_rate);

// Every metric kind with its settings (for the catalogue).
std::vector<TypeInfo> MetricKinds();

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_METRICS_METRIC_H_
