#include "worker/sim/metrics/metric.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "Eigen/Core"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/field_error.h"
#include "common/status_macros.h"
#include "common/text/suggest.h"
#include "worker/sim/metrics/iso2631.h"
#include "worker/sim/metrics/vibration.h"
#include "worker/sim/metrics/weighting_filter.h"
#include "worker/sim/metrics/welch.h"
#include "worker/sim/metrics/window.h"

namespace sprung::sim {
namespace {

constexpr std::size_t kMinWelchSamples = 16;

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

// The kinds that weight one output with `weighting` and reduce it.
bool IsWeightedKind(const std::string& kind) {
  return kind == "weighted_rms" || kind == "mtvv" || kind == "vdv" || kind == "crest_factor";
}

// The kinds that read several outputs, named in `output` separated by commas, and how many.
std::size_t OutputCount(const std::string& kind) {
  if (kind == "total_value") return 3;
  if (kind == "isolation_rate") return 2;
  return 1;
}

bool IsIsoKind(const std::string& kind) { return IsWeightedKind(kind) || OutputCount(kind) > 1; }

// Every listed output named (no empty entry) and as many as the kind reads.
bool OutputsComplete(const MetricSpec& spec) {
  const std::vector<std::string> outputs = MetricOutputs(spec);
  return outputs.size() == OutputCount(spec.kind) &&
         std::none_of(outputs.begin(), outputs.end(),
                      [](const std::string& o) { return o.empty(); });
}

// The `weighting` and `output` settings of the ISO 2631-1 kinds, and `weighting` being unset
// everywhere else.
absl::Status ValidateIsoSettings(const MetricSpec& spec, double sample_rate,
                                 const std::string& field) {
  if (!IsIsoKind(spec.kind)) {
    if (spec.weighting.empty()) return absl::OkStatus();
    return FieldError(absl::StrCat(field, ".weighting"),
                      "applies only to kinds weighted_rms, mtvv, vdv, crest_factor, "
                      "total_value and isolation_rate");
  }
  if (!std::isfinite(sample_rate) || !(sample_rate > 0.0)) {
    return FieldError(absl::StrCat(field, ".kind"),
                      absl::StrCat(spec.kind, " needs a sampled output (sample rate > 0)"));
  }
  if (IsWeightedKind(spec.kind)) {
    if (spec.weighting.empty()) {
      return FieldError(absl::StrCat(field, ".weighting"),
                        absl::StrCat("required for kind ", spec.kind, " (",
                                     absl::StrJoin(KnownWeightingNames(), ", "), ")"));
    }
    absl::StatusOr<Weighting> w = ParseWeighting(spec.weighting);
    if (!w.ok()) return FieldError(absl::StrCat(field, ".weighting"), w.status().message());
    return absl::OkStatus();
  }
  if (spec.kind == "isolation_rate") {
    // Optional: both records are weighted alike; unset means unweighted, as in the multi-island GA
    // cab suspension paper (docs/references.md, 002).
    if (!spec.weighting.empty()) {
      absl::StatusOr<Weighting> w = ParseWeighting(spec.weighting);
      if (!w.ok()) return FieldError(absl::StrCat(field, ".weighting"), w.status().message());
    }
    if (!OutputsComplete(spec)) {
      return FieldError(
          absl::StrCat(field, ".output"),
          absl::StrCat("isolation_rate needs two outputs 'upper,lower' (got '", spec.output, "')"));
    }
    return absl::OkStatus();
  }
  absl::StatusOr<TotalValueFactors> factors = ParseTotalValueFactors(spec.weighting);
  if (!factors.ok()) {
    return FieldError(absl::StrCat(field, ".weighting"), factors.status().message());
  }
  if (!OutputsComplete(spec)) {
    return FieldError(
        absl::StrCat(field, ".output"),
        absl::StrCat("total_value needs three outputs 'x,y,z' (got '", spec.output, "')"));
  }
  return absl::OkStatus();
}

// Every sample of every record must be finite: the weighting filter runs over the whole record,
// so a NaN outside the window would still reach it.
absl::Status CheckFinite(const MetricSpec& spec, std::span<const double> x, std::size_t offset,
                         std::string_view output) {
  // A vectorised scan first (x * 0 is 0 for a finite x, NaN otherwise, so the sum is 0
  // exactly when every sample is finite); the loop below only runs to name the sample.
  const Eigen::Map<const Eigen::ArrayXd> all(x.data(), static_cast<Eigen::Index>(x.size()));
  if ((all * 0.0).sum() == 0.0) return absl::OkStatus();
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      const std::string which =
          output.empty() ? "output" : absl::StrCat("output '", std::string(output), "'");
      return absl::FailedPreconditionError(
          absl::StrCat(Label(spec), ": ", which, " sample ", offset + i, " is not finite"));
    }
  }
  return absl::OkStatus();
}

// The ISO 2631-1 kinds. REQUIRES: ValidateMetric passed, records.size() == MetricOutputs().size()
// and every record holds `range`.
absl::StatusOr<double> ComputeIsoMetric(const MetricSpec& spec,
                                        std::span<const std::span<const double>> records,
                                        double sample_rate, const SampleRange& range) {
  const std::vector<std::string> outputs = MetricOutputs(spec);
  for (std::size_t i = 0; i < records.size(); ++i) {
    SPRUNG_RETURN_IF_ERROR(CheckFinite(spec, records[i], 0, outputs[i]));
  }
  // The weighted record cut to the window.
  auto weighted = [&](Weighting w, std::span<const double> record) {
    std::vector<double> a = ApplyWeighting(w, record, sample_rate);
    return std::vector<double>(a.begin() + static_cast<std::ptrdiff_t>(range.begin),
                               a.begin() + static_cast<std::ptrdiff_t>(range.end));
  };
  if (spec.kind == "total_value") {
    // ISO 2631-1 7.2.3 / 8.2.3: Wd on the horizontal axes, Wk on the vertical one.
    SPRUNG_ASSIGN_OR_RETURN(TotalValueFactors k, ParseTotalValueFactors(spec.weighting));
    const double x = k.kx * Rms(weighted(Weighting::kWd, records[0]));
    const double y = k.ky * Rms(weighted(Weighting::kWd, records[1]));
    const double z = k.kz * Rms(weighted(Weighting::kWk, records[2]));
    return std::sqrt(x * x + y * y + z * z);
  }
  if (spec.kind == "isolation_rate") {
    // eps = 1 - RMS_upper / RMS_lower across a mount, as the multi-island GA cab suspension paper
    // defines it (docs/references.md, 002).
    Weighting w = Weighting::kNone;
    if (!spec.weighting.empty()) {
      SPRUNG_ASSIGN_OR_RETURN(w, ParseWeighting(spec.weighting));
    }
    const double upper = Rms(weighted(w, records[0]));
    const double lower = Rms(weighted(w, records[1]));
    if (!(lower > 0.0)) {
      return absl::FailedPreconditionError(
          absl::StrCat(Label(spec), ": the lower output '", outputs[1],
                       "' is zero in the window; an isolation rate needs motion below the mount"));
    }
    return 1.0 - upper / lower;
  }
  SPRUNG_ASSIGN_OR_RETURN(Weighting w, ParseWeighting(spec.weighting));
  const std::vector<double> a = weighted(w, records[0]);
  if (spec.kind == "weighted_rms") return Rms(a);
  if (spec.kind == "mtvv") return Mtvv(a, sample_rate);
  if (spec.kind == "vdv") return Vdv(a, sample_rate);
  return CrestFactor(a);  // crest_factor, the last weighted kind
}

}  // namespace

std::vector<std::string> MetricOutputs(const MetricSpec& spec) {
  if (OutputCount(spec.kind) == 1) return {spec.output};
  std::vector<std::string> out = absl::StrSplit(spec.output, ',');
  for (std::string& name : out) absl::StripAsciiWhitespace(&name);
  return out;
}

absl::Status ValidateMetric(const MetricSpec& spec, double sample_rate, double duration,
                            std::string_view field_view) {
  const std::string field(field_view);  // this Abseil's StrCat wants absl::string_view
  std::vector<std::string> known;
  if (!KnownKind(spec.kind, &known)) {
    return FieldError(absl::StrCat(field, ".kind"),
                      text::UnknownNameMessage("metric kind", spec.kind, known));
  }
  if (!std::isfinite(spec.t_start) || spec.t_start < 0.0) {
    return FieldError(absl::StrCat(field, ".t_start"), "must be finite and >= 0");
  }
  if (!std::isfinite(spec.t_end) || spec.t_end < 0.0) {
    return FieldError(absl::StrCat(field, ".t_end"), "must be finite and >= 0 (0: end of record)");
  }
  if (spec.t_end != 0.0 && spec.t_end <= spec.t_start) {
    return FieldError(
        absl::StrCat(field, ".t_end"),
        absl::StrCat("must exceed t_start (", spec.t_start, " s), got ", spec.t_end, " s"));
  }
  const bool windowed = HasWindow(spec.t_start, spec.t_end);
  if (windowed && !(sample_rate > 0.0)) {
    return FieldError(absl::StrCat(field, spec.t_end != 0.0 ? ".t_end" : ".t_start"),
                      "a time window needs a sampled (dynamic) output");
  }
  if (duration > 0.0) {
    if (spec.t_start >= duration) {
      return FieldError(absl::StrCat(field, ".t_start"),
                        absl::StrCat("must be before the end of the scenario (", duration,
                                     " s), got ", spec.t_start, " s"));
    }
    if (spec.t_end > duration * (1.0 + 1e-12)) {
      return FieldError(
          absl::StrCat(field, ".t_end"),
          absl::StrCat("exceeds the scenario duration (", duration, " s): ", spec.t_end, " s"));
    }
  }
  SPRUNG_RETURN_IF_ERROR(ValidateIsoSettings(spec, sample_rate, field));
  if (spec.kind != "psd_band") {
    if (spec.f_low != 0.0) {
      return FieldError(absl::StrCat(field, ".f_low"), "applies only to kind psd_band");
    }
    if (spec.f_high != 0.0) {
      return FieldError(absl::StrCat(field, ".f_high"), "applies only to kind psd_band");
    }
    return absl::OkStatus();
  }
  if (!std::isfinite(sample_rate) || !(sample_rate > 0.0)) {
    return FieldError(absl::StrCat(field, ".kind"),
                      "psd_band needs a sampled output (sample rate > 0)");
  }
  const double nyquist = 0.5 * sample_rate;
  if (!std::isfinite(spec.f_low) || !(spec.f_low > 0.0)) {
    return FieldError(absl::StrCat(field, ".f_low"), "must be finite and > 0");
  }
  if (!std::isfinite(spec.f_high) || spec.f_high > nyquist) {
    return FieldError(absl::StrCat(field, ".f_high"),
                      absl::StrCat("must not exceed the Nyquist frequency ", nyquist, " Hz, got ",
                                   spec.f_high, " Hz"));
  }
  if (spec.f_low >= spec.f_high) {
    return FieldError(
        absl::StrCat(field, ".f_low"),
        absl::StrCat("must be below f_high (", spec.f_high, " Hz), got ", spec.f_low, " Hz"));
  }
  if (duration > 0.0) {
    // The solver records floor(duration * fs) samples at k / fs (worker/sim/solver), with the
    // same relative nudge against binary rounding; cut to the window.
    const auto n = static_cast<std::size_t>(std::floor(duration * sample_rate * (1.0 + 1e-12)));
    const SampleRange range = WindowSamples(n, sample_rate, spec.t_start, spec.t_end);
    if (range.size() < kMinWelchSamples) {
      return FieldError(absl::StrCat(field, windowed ? ".t_end" : ".kind"),
                        absl::StrCat("psd_band needs at least ", kMinWelchSamples,
                                     " samples in its window, has ", range.size()));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<double> ComputeMetric(const MetricSpec& spec, std::span<const double> samples,
                                     double sample_rate) {
  if (OutputCount(spec.kind) > 1) {
    return absl::InvalidArgumentError(absl::StrCat(Label(spec), ": ", spec.kind,
                                                   " needs the records of its ",
                                                   OutputCount(spec.kind), " outputs"));
  }
  const std::span<const double> records[] = {samples};
  return ComputeMetric(spec, records, sample_rate);
}

absl::StatusOr<double> ComputeMetric(const MetricSpec& spec,
                                     std::span<const std::span<const double>> records,
                                     double sample_rate, SpectrumCache* spectra) {
  SPRUNG_RETURN_IF_ERROR(ValidateMetric(spec, sample_rate, 0.0, Label(spec)));
  const std::size_t outputs = MetricOutputs(spec).size();
  if (records.size() != outputs) {
    return absl::InvalidArgumentError(
        absl::StrCat(Label(spec), ": needs ", outputs, " records, got ", records.size()));
  }
  for (std::span<const double> r : records) {
    if (r.size() != records[0].size()) {
      return absl::InvalidArgumentError(
          absl::StrCat(Label(spec), ": records of different lengths (", records[0].size(), " and ",
                       r.size(), " samples)"));
    }
  }
  const std::span<const double> samples = records[0];
  const SampleRange range = WindowSamples(samples.size(), sample_rate, spec.t_start, spec.t_end);
  if (range.size() == 0) {
    return absl::InvalidArgumentError(absl::StrCat(Label(spec), ": window [", spec.t_start, ", ",
                                                   spec.t_end, ") s holds no samples of the ",
                                                   samples.size(), "-sample record"));
  }
  if (IsIsoKind(spec.kind)) return ComputeIsoMetric(spec, records, sample_rate, range);
  const std::span<const double> x = samples.subspan(range.begin, range.size());
  SPRUNG_RETURN_IF_ERROR(CheckFinite(spec, x, range.begin, ""));
  const auto n = static_cast<double>(x.size());
  const std::string& kind = spec.kind;
  // Eigen's sums run in SIMD lanes (a fixed order for a given build).
  const Eigen::Map<const Eigen::ArrayXd> values(x.data(), static_cast<Eigen::Index>(x.size()));
  if (kind == "rms") return std::sqrt(values.square().sum() / n);
  if (kind == "mean") return values.sum() / n;
  if (kind == "min") return *std::min_element(x.begin(), x.end());
  if (kind == "max") return *std::max_element(x.begin(), x.end());
  if (kind == "max_abs" || kind == "max_abs_deg") {
    double m = 0.0;
    for (double v : x) m = std::max(m, std::abs(v));
    // Angles are outputs in rad; the multi-island GA cab suspension paper (docs/references.md, 002)
    // states its roll and pitch limits in degrees.
    return kind == "max_abs_deg" ? m * 180.0 / std::numbers::pi : m;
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
  if (spectra != nullptr) return BandIntegral(spectra->Get(x, sample_rate), spec.f_low, spec.f_high);
  return BandIntegral(Welch(x, sample_rate), spec.f_low, spec.f_high);
}

}  // namespace sprung::sim
