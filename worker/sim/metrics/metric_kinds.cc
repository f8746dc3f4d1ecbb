// The catalogue entries of every metric kind. The window settings are common to all kinds;
// f_low and f_high belong to psd_band alone.
#include <limits>

#include "worker/sim/metrics/metric.h"

namespace sprung::sim {
namespace {

constexpr double kNoLimit = std::numeric_limits<double>::max();

ParameterInfo Setting(std::string name, std::string unit, std::string description) {
  ParameterInfo p;
  p.name = std::move(name);
  p.unit = std::move(unit);
  p.description = std::move(description);
  p.default_value = 0.0;
  p.min = 0.0;
  p.max = kNoLimit;
  return p;
}

}  // namespace

std::vector<TypeInfo> MetricKinds() {
  const std::vector<ParameterInfo> window = {
      Setting("t_start", "s", "window start (inclusive); 0: record start"),
      Setting("t_end", "s", "window end (exclusive); 0: record end"),
  };
  std::vector<TypeInfo> kinds = {
      {"rms", "root mean square of the raw samples (mean not removed)", window},
      {"mean", "arithmetic mean", window},
      {"min", "smallest sample", window},
      {"max", "largest sample", window},
      {"max_abs", "largest |sample|", window},
      {"peak_to_peak", "max - min (a window isolates e.g. the first event)", window},
      {"psd_band",
       "integral over [f_low, f_high] of the Welch PSD (Hann, 50 % overlap, mean removed per "
       "segment, segment = largest power of two <= n/4): the band's mean square, units^2",
       window},
      {"value", "the last sample in the window (a static model records exactly one)", window},
  };
  for (TypeInfo& kind : kinds) {
    if (kind.name != "psd_band") continue;
    kind.parameters.push_back(Setting("f_low", "Hz", "band start, > 0"));
    kind.parameters.push_back(Setting("f_high", "Hz", "band end, > f_low, <= Nyquist"));
  }
  return kinds;
}

}  // namespace sprung::sim
