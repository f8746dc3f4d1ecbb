#include "worker/sim/metrics/weighting_filter.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "absl/strings/str_cat.h"
#include "unsupported/Eigen/FFT"

namespace sprung::sim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// An analog second-order factor (B2 s^2 + B1 s + B0) / (A2 s^2 + A1 s + A0) and the frequency
// (rad/s) at which its bilinear image is to match it exactly.
struct AnalogSection {
  double b2, b1, b0, a2, a1, a0;
  double prewarp;
};

// The factors of W present for this weighting, in the order Hh, Hl, Ht, Hs.
std::vector<AnalogSection> AnalogSections(const WeightingParameters& p) {
  const double w1 = kTwoPi * p.f1, w2 = kTwoPi * p.f2, w4 = kTwoPi * p.f4;
  std::vector<AnalogSection> out;
  out.push_back({1, 0, 0, 1, std::numbers::sqrt2 * w1, w1 * w1, w1});
  out.push_back({0, 0, w2 * w2, 1, std::numbers::sqrt2 * w2, w2 * w2, w2});
  // 1 / w3 is 0 for f3 = inf (Wf): the transition then has no zero. f4 = inf (Wj): no
  // transition at all (its prewarp frequency would be infinite).
  if (std::isfinite(p.f4)) {
    out.push_back({0, 1.0 / (kTwoPi * p.f3), 1, 1.0 / (w4 * w4), 1.0 / (p.q4 * w4), 1, w4});
  }
  if (std::isfinite(p.f5)) {
    const double w5 = kTwoPi * p.f5, w6 = kTwoPi * p.f6;
    out.push_back({1, w5 / p.q5, w5 * w5, 1, w6 / p.q6, w6 * w6, std::sqrt(w5 * w6)});
  }
  return out;
}

// Slowest decay rate (1/s) among W's poles: each denominator w^2 + (w / Q) s + s^2 has poles
// with real part -w / (2 Q) (all Q here exceed 1/2, so the poles are complex).
double SlowestDecay(const WeightingParameters& p) {
  double rate = kTwoPi * p.f1 / std::numbers::sqrt2;
  rate = std::min(rate, kTwoPi * p.f2 / std::numbers::sqrt2);
  if (std::isfinite(p.f4)) rate = std::min(rate, kTwoPi * p.f4 / (2.0 * p.q4));
  if (std::isfinite(p.f6)) rate = std::min(rate, kTwoPi * p.f6 / (2.0 * p.q6));
  return rate;
}

}  // namespace

double MinIirSampleRate(Weighting weighting) {
  if (weighting == Weighting::kNone) return 0.0;
  const WeightingParameters& p = ParametersOf(weighting);
  double top = 0.0;
  for (double f : {p.f1, p.f2, p.f3, p.f4, p.f5, p.f6}) {
    if (std::isfinite(f)) top = std::max(top, f);
  }
  return 20.0 * top;
}

absl::StatusOr<WeightingFilter> WeightingFilter::Design(Weighting weighting, double sample_rate) {
  const double min_rate = MinIirSampleRate(weighting);
  if (!std::isfinite(sample_rate) || sample_rate < min_rate || !(sample_rate > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("the IIR ", std::string(WeightingName(weighting)),
                     " filter needs a sample rate >= ", min_rate, " Hz (got ", sample_rate, ")"));
  }
  WeightingFilter filter;
  filter.sample_rate_ = sample_rate;
  if (weighting == Weighting::kNone) return filter;
  const WeightingParameters& p = ParametersOf(weighting);
  filter.gain_ = p.k;
  for (const AnalogSection& a : AnalogSections(p)) {
    // s = c (1 - z^-1) / (1 + z^-1) with c = w / tan(w T / 2): exact at w = prewarp.
    const double c = a.prewarp / std::tan(a.prewarp / (2.0 * sample_rate));
    const double c2 = c * c;
    const double n0 = a.b2 * c2 + a.b1 * c + a.b0, n1 = 2.0 * (a.b0 - a.b2 * c2),
                 n2 = a.b2 * c2 - a.b1 * c + a.b0;
    const double d0 = a.a2 * c2 + a.a1 * c + a.a0, d1 = 2.0 * (a.a0 - a.a2 * c2),
                 d2 = a.a2 * c2 - a.a1 * c + a.a0;
    Biquad q;
    q.b0 = n0 / d0;
    q.b1 = n1 / d0;
    q.b2 = n2 / d0;
    q.a1 = d1 / d0;
    q.a2 = d2 / d0;
    filter.sections_.push_back(q);
  }
  return filter;
}

double WeightingFilter::Step(double x) {
  double v = gain_ * x;
  for (Biquad& q : sections_) {
    const double y = q.b0 * v + q.s1;
    q.s1 = q.b1 * v - q.a1 * y + q.s2;
    q.s2 = q.b2 * v - q.a2 * y;
    v = y;
  }
  return v;
}

void WeightingFilter::Reset() {
  for (Biquad& q : sections_) q.s1 = q.s2 = 0.0;
}

std::vector<double> WeightingFilter::Filter(std::span<const double> samples) {
  Reset();
  std::vector<double> out(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) out[i] = Step(samples[i]);
  return out;
}

double WeightingFilter::Gain(double f) const {
  const std::complex<double> z1 = std::polar(1.0, -kTwoPi * f / sample_rate_);  // z^-1
  std::complex<double> h = gain_;
  for (const Biquad& q : sections_) {
    h *= (q.b0 + z1 * (q.b1 + z1 * q.b2)) / (1.0 + z1 * (q.a1 + z1 * q.a2));
  }
  return std::abs(h);
}

std::vector<double> WeightInFrequencyDomain(Weighting weighting, std::span<const double> samples,
                                            double sample_rate) {
  if (weighting == Weighting::kNone || samples.empty()) {
    return std::vector<double>(samples.begin(), samples.end());
  }
  // 25 decay times of the slowest pole: its impulse response has fallen to e^-25 (1e-11)
  // before the circular convolution wraps it onto the record's start.
  const double tail = 25.0 / SlowestDecay(ParametersOf(weighting)) * sample_rate;
  std::size_t m = 16;
  while (static_cast<double>(m) < static_cast<double>(samples.size()) + tail) m *= 2;
  std::vector<std::complex<double>> time(m, 0.0), bins;
  for (std::size_t i = 0; i < samples.size(); ++i) time[i] = samples[i];
  Eigen::FFT<double> fft;
  fft.fwd(bins, time);
  const double df = sample_rate / static_cast<double>(m);
  for (std::size_t k = 0; k <= m / 2; ++k) {
    const std::complex<double> w = WeightingResponse(weighting, static_cast<double>(k) * df);
    bins[k] *= w;
    if (k > 0 && k < m / 2) bins[m - k] = std::conj(bins[k]);
  }
  // A real signal's Nyquist bin is real; keep the real part of the weighted one.
  bins[m / 2] = bins[m / 2].real();
  fft.inv(time, bins);  // Eigen scales the inverse by 1/m
  std::vector<double> out(samples.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = time[i].real();
  return out;
}

std::vector<double> ApplyWeighting(Weighting weighting, std::span<const double> samples,
                                   double sample_rate) {
  if (weighting == Weighting::kNone) return std::vector<double>(samples.begin(), samples.end());
  if (sample_rate >= MinIirSampleRate(weighting)) {
    absl::StatusOr<WeightingFilter> filter = WeightingFilter::Design(weighting, sample_rate);
    if (filter.ok()) return filter->Filter(samples);
  }
  return WeightInFrequencyDomain(weighting, samples, sample_rate);
}

}  // namespace sprung::sim
