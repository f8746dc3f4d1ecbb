// Metrics: numbers computed from sampled outputs (RMS, max |x|, peak-to-peak, Welch PSD band
// integral, ISO 2631-1 weighted RMS, MTVV, VDV, crest factor, total value, isolation rate,
// ...). Pure
// functions; thread-safe.
#ifndef SPRUNG_WORKER_SIM_METRICS_METRIC_H_
#define SPRUNG_WORKER_SIM_METRICS_METRIC_H_

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "worker/sim/catalogue.h"
#include "worker/sim/metrics/welch.h"
#include "worker/sim/spec.h"

namespace sprung::sim {

// Checks a metric's kind and settings (band inside (0, Nyquist], window order) before any
// simulation; `field` prefixes messages (e.g. "metrics[2]").
absl::Status ValidateMetric(const MetricSpec& spec, double sample_rate, double duration,
                            std::string_view field);

// Computes the metric over `samples` taken at `sample_rate` Hz (sample k at k / sample_rate),
// restricted to [t_start, t_end) when a window is set. The ISO 2631-1 kinds weight the whole
// record (the filter starts from rest at sample 0) and then take the window, so t_start can
// leave the filter's start-up transient out. Kinds total_value (three records) and
// isolation_rate (two) need the overload below (this one returns INVALID_ARGUMENT for them).
absl::StatusOr<double> ComputeMetric(const MetricSpec& spec, std::span<const double> samples,
                                     double sample_rate);

// The outputs a metric reads, in order: a total_value's `output` "x,y,z" or an
// isolation_rate's "upper,lower" split at the commas (whitespace around names dropped), else
// {output}.
std::vector<std::string> MetricOutputs(const MetricSpec& spec);

// As above with records[i] the samples of MetricOutputs(spec)[i], all of one length.
// INVALID_ARGUMENT when the count or the lengths do not match. With `spectra`, psd_band
// metrics of the same samples share one Welch spectrum (the same values as without).
absl::StatusOr<double> ComputeMetric(const MetricSpec& spec,
                                     std::span<const std::span<const double>> records,
                                     double sample_rate, SpectrumCache* spectra = nullptr);

// Every metric kind with its settings (for the catalogue).
std::vector<TypeInfo> MetricKinds();

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_METRICS_METRIC_H_
