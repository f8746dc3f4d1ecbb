#include "worker/sim/metrics/metric.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/status_macros.h"
#include "worker/sim/metrics/welch.h"
#include "worker/sim/metrics/window.h"

namespace sprung::sim {
namespace {

constexpr std::size_t kMinWelchSamples = 16;

absl::Status FieldError(const std::string& field, absl::string_view setting,
                        absl::string_view what) {
  return absl::InvalidArgumentError(absl::StrCat(field, ".", setting, ": ", what));
}

bool KnownKind(const std::string& kind, std::vector<std::string>* known) {
  bool found = false;
  for (const TypeInfo& info : MetricKinds()) {
    known->push_back(info.name);
    found |= info.name == kind;
  }
  return found;
}

// Name used in ComputeMetric's messages, which have no field path.
std::string Label(const MetricSpec& spec) {
  return spec.name.empty() ? absl::StrCat("metric of kind '", spec.kind, "'")
                           : absl::StrCat("metric '", spec.name, "'");
}

}  // namespace

absl::Status ValidateMetric(const MetricSpec& spec, double sample_rate, double duration,
                            std::string_view field_view) {
  const std::string field(field_view);  // this Abseil's StrCat wants absl::string_view
  std::vector<std::string> known;
  if (!KnownKind(spec.kind, &known)) {
    return FieldError(field, "kind",
                      absl::StrCat("unknown metric kind '", spec.kind,
                                   "' (known: ", absl::StrJoin(known, ", "), ")"));
  }
  if (!std::isfinite(spec.t_start) || spec.t_start < 0.0) {
    return FieldError(field, "t_start", "must be finite and >= 0");
  }
  if (!std::isfinite(spec.t_end) || spec.t_end < 0.0) {
    return FieldError(field, "t_end", "must be finite and >= 0 (0: end of record)");
  }
  if (spec.t_end != 0.0 && spec.t_end <= spec.t_start) {
    return FieldError(
        field, "t_end",
        absl::StrCat("must exceed t_start (", spec.t_start, " s), got ", spec.t_end, " s"));
  }
  const bool windowed = HasWindow(spec.t_start, spec.t_end);
  if (windowed && !(sample_rate > 0.0)) {
    return FieldError(field, spec.t_end != 0.0 ? "t_end" : "t_start",
                      "a time window needs a sampled (dynamic) output");
  }
  if (duration > 0.0) {
    if (spec.t_start >= duration) {
      return FieldError(field, "t_start",
                        absl::StrCat("must be before the end of the scenario (", duration,
                                     " s), got ", spec.t_start, " s"));
    }
    if (spec.t_end > duration * (1.0 + 1e-12)) {
      return FieldError(
          field, "t_end",
          absl::StrCat("exceeds the scenario duration (", duration, " s): ", spec.t_end, " s"));
    }
  }
  if (spec.kind != "psd_band") {
    if (spec.f_low != 0.0) return FieldError(field, "f_low", "applies only to kind psd_band");
    if (spec.f_high != 0.0) return FieldError(field, "f_high", "applies only to kind psd_band");
    return absl::OkStatus();
  }
  if (!std::isfinite(sample_rate) || !(sample_rate > 0.0)) {
    return FieldError(field, "kind", "psd_band needs a sampled output (sample rate > 0)");
  }
  const double nyquist = 0.5 * sample_rate;
  if (!std::isfinite(spec.f_low) || !(spec.f_low > 0.0)) {
    return FieldError(field, "f_low", "must be finite and > 0");
  }
  if (!std::isfinite(spec.f_high) || spec.f_high > nyquist) {
    return FieldError(field, "f_high",
                      absl::StrCat("must not exceed the Nyquist frequency ", nyquist, " Hz, got ",
                                   spec.f_high, " Hz"));
  }
  if (spec.f_low >= spec.f_high) {
    return FieldError(
        field, "f_low",
        absl::StrCat("must be below f_high (", spec.f_high, " Hz), got ", spec.f_low, " Hz"));
  }
  if (duration > 0.0) {
    // The solver records floor(duration * fs) samples at k / fs (worker/sim/solver), with the
    // same relative nudge against binary rounding; cut to the window.
    const auto n = static_cast<std::size_t>(std::floor(duration * sample_rate * (1.0 + 1e-12)));
    const SampleRange range = WindowSamples(n, sample_rate, spec.t_start, spec.t_end);
    if (range.size() < kMinWelchSamples) {
      return FieldError(field, windowed ? "t_end" : "kind",
                        absl::StrCat("psd_band needs at least ", kMinWelchSamples,
                                     " samples in its window, has ", range.size()));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<double> ComputeMetric(const MetricSpec& spec, std::span<const double> samples,
                                     double sample_rate) {
  SPRUNG_RETURN_IF_ERROR(ValidateMetric(spec, sample_rate, 0.0, Label(spec)));
  const SampleRange range = WindowSamples(samples.size(), sample_rate, spec.t_start, spec.t_end);
  if (range.size() == 0) {
    return absl::InvalidArgumentError(absl::StrCat(Label(spec), ": window [", spec.t_start, ", ",
                                                   spec.t_end, ") s holds no samples of the ",
                                                   samples.size(), "-sample record"));
  }
  const std::span<const double> x = samples.subspan(range.begin, range.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      return absl::FailedPreconditionError(
          absl::StrCat(Label(spec), ": output sample ", range.begin + i, " is not finite"));
    }
  }
  const auto n = static_cast<double>(x.size());
  const std::string& kind = spec.kind;
  if (kind == "rms" || kind == "mean") {
    double sum = 0.0;
    for (double v : x) sum += kind == "rms" ? v * v : v;
    return kind == "rms" ? std::sqrt(sum / n) : sum / n;
  }
  if (kind == "min") return *std::min_element(x.begin(), x.end());
  if (kind == "max") return *std::max_element(x.begin(), x.end());
  if (kind == "max_abs") {
    double m = 0.0;
    for (double v : x) m = std::max(m, std::abs(v));
    return m;
  }
  if (kind == "peak_to_peak") {
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    return *hi - *lo;
  }
  if (kind == "value") return x.back();
  // psd_band, the only kind left after validation.
  if (x.size() < kMinWelchSamples) {
    return absl::InvalidArgumentError(absl::StrCat(Label(spec), ": psd_band needs at least ",
                                                   kMinWelchSamples, " samples, has ", x.size()));
  }
  return BandIntegral(Welch(x, sample_rate), spec.f_low, spec.f_high);
}

}  // namespace sprung::sim
