// The catalogue entries of every metric kind. The window settings are common to all kinds;
// f_low and f_high belong to psd_band alone. `weighting` is a string setting, so it appears in
// the descriptions of the ISO 2631-1 kinds rather than as a (numeric) ParameterInfo.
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
      {"max_abs_deg", "largest |sample| of an angle output (rad) in degrees", window},
      {"peak_to_peak", "max - min (a window isolates e.g. the first event)", window},
      {"psd_band",
       "integral over [f_low, f_high] of the Welch PSD (Hann, 50 % overlap, mean removed per "
       "segment, segment = largest power of two <= n/4): the band's mean square, units^2",
       window},
      {"value", "the last sample in the window (a static model records exactly one)", window},
      {"weighted_rms", "ISO 2631-1 weighted RMS a_w of the output (weighting Wk, Wd, Wf, Wc, We, Wj or none)",
       window},
      {"mtvv",
       "ISO 2631-1 maximum transient vibration value: max of the exponential running RMS of a_w, "
       "tau = 1 s, started at the window's start",
       window},
      {"vdv", "ISO 2631-1 vibration dose value (integral a_w^4 dt)^(1/4), m/s^1.75", window},
      {"crest_factor", "max |a_w| / a_w RMS (ISO 2631-1: above 9, report VDV too)", window},
      {"total_value",
       "ISO 2631-1 total value sqrt((kx a_xw)^2 + (ky a_yw)^2 + (kz a_zw)^2) of output 'x,y,z' "
       "(Wd on x, y; Wk on z); weighting 'health' (1.4, 1.4, 1; default), 'comfort' or "
       "'kx,ky,kz'",
       window},
      {"isolation_rate",
       "mount isolation rate 1 - RMS(upper) / RMS(lower) of output 'upper,lower' (ref. 002); "
       "optional weighting (Wk, Wd, ...) applied to both, unset: unweighted",
       window},
  };
  for (TypeInfo& kind : kinds) {
    if (kind.name == "psd_band") {
      kind.parameters.push_back(Setting("f_low", "Hz", "band start, > 0"));
      kind.parameters.push_back(Setting("f_high", "Hz", "band end, > f_low, <= Nyquist"));
    }
  }
  return kinds;
}

}  // namespace sprung::sim
