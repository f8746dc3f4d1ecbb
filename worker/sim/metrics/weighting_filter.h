// Applying an ISO 2631-1 weighting (iso2631.h) to a uniformly sampled record.
//
// Two discretisations of the analog definition:
// - WeightingFilter, a causal IIR cascade of four biquads, one per factor of W, each mapped by
//   the bilinear transform prewarped at its own natural frequency (w1, w2, w4, and sqrt(w5 w6)
//   for the step). It behaves like an instrument's filter started from rest. The bilinear map
//   squeezes the whole analog axis below Nyquist, so its gain drifts from |W| as f approaches
//   fs / 2; it is used only when fs >= MinIirSampleRate() = 20 x the highest finite corner
//   frequency (2000 Hz for Wk and Wd, f2 = 100 Hz; 12.6 Hz for Wf, f2 = 0.63 Hz). There the
//   gain stays within 0.36 % of |W| up to 80 Hz for Wk/Wd, and within 0.7 % up to 0.5 Hz for
//   Wf (weighting_filter_test); at 10 x it would be 1.4 % and 2.5 %, which is why 20 x.
// - WeightInFrequencyDomain: zero-pad, FFT, multiply bin k by W(j 2 pi k fs / P), inverse FFT.
//   Exact gain and phase at every frequency the record can hold, at any sample rate; the pad
//   (the record length plus 25 decay times of W's slowest pole) makes it the response of the
//   analog filter started from rest, like the IIR, up to the record's band limitation.
// ApplyWeighting picks the IIR when its rate allows and the frequency-domain form below it, so
// records sampled at e.g. 200 Hz (as by Zhao et al., docs/references.md, 001) are still weighted
// correctly.
//
// WeightingFilter is a value type, not thread-safe (it carries state); the free functions are
// pure and thread-safe.
#ifndef SPRUNG_WORKER_SIM_METRICS_WEIGHTING_FILTER_H_
#define SPRUNG_WORKER_SIM_METRICS_WEIGHTING_FILTER_H_

#include <array>
#include <span>
#include <vector>

#include "absl/status/statusor.h"
#include "worker/sim/metrics/iso2631.h"

namespace sprung::sim {

// Lowest sample rate (Hz) at which WeightingFilter is designed: 20 x the highest finite corner
// frequency among f1..f6. 0 for kNone.
double MinIirSampleRate(Weighting weighting);

class WeightingFilter {
 public:
  // INVALID_ARGUMENT when sample_rate < MinIirSampleRate(weighting) or not finite.
  static absl::StatusOr<WeightingFilter> Design(Weighting weighting, double sample_rate);

  // Feeds one sample, returns one weighted sample.
  double Step(double x);
  // Back to rest (all delay elements zero).
  void Reset();
  // Reset, then filter `samples`.
  std::vector<double> Filter(std::span<const double> samples);

  // The discrete gain |H(e^{j 2 pi f / fs})|, to compare with WeightingMagnitude.
  double Gain(double f) const;

 private:
  // Direct form II transposed: y = b0 x + s1; s1 = b1 x - a1 y + s2; s2 = b2 x - a2 y.
  struct Biquad {
    double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
    double s1 = 0, s2 = 0;
  };
  WeightingFilter() = default;

  std::vector<Biquad> sections_;
  double gain_ = 1.0;  // K
  double sample_rate_ = 0.0;
};

// The frequency-domain weighting described above. REQUIRES: sample_rate > 0.
std::vector<double> WeightInFrequencyDomain(Weighting weighting, std::span<const double> samples,
                                            double sample_rate);

// The weighted record: a copy for kNone, WeightingFilter when sample_rate >=
// MinIirSampleRate(weighting), else WeightInFrequencyDomain. REQUIRES: sample_rate > 0.
std::vector<double> ApplyWeighting(Weighting weighting, std::span<const double> samples,
                                   double sample_rate);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_METRICS_WEIGHTING_FILTER_H_
