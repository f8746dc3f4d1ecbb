#include "worker/sim/metrics/welch.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "common/status_macros.h"
#include "unsupported/Eigen/FFT"

namespace sprung::sim {
namespace {

std::size_t DefaultSegmentLength(std::size_t n) {
  std::size_t length = 16;
  while (length * 2 <= n / 4) length *= 2;
  return length;
}

}  // namespace

Spectrum Welch(std::span<const double> samples, double sample_rate, const WelchOptions& options) {
  SPRUNG_CHECK(samples.size() >= 16 && sample_rate > 0.0);
  const std::size_t n = samples.size();
  const std::size_t length =
      std::min(n, options.segment_length > 0 ? options.segment_length : DefaultSegmentLength(n));
  const double overlap = std::clamp(options.overlap, 0.0, 0.99);
  const std::size_t step = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::lround(static_cast<double>(length) * (1.0 - overlap))));

  // Periodic Hann window (the DFT-even form used for spectral estimation).
  std::vector<double> window(length);
  double window_power = 0.0;
  for (std::size_t i = 0; i < length; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) /
                                     static_cast<double>(length));
    window_power += window[i] * window[i];
  }

  const std::size_t bins = length / 2 + 1;
  Spectrum spectrum;
  spectrum.df = sample_rate / static_cast<double>(length);
  spectrum.psd.assign(bins, 0.0);
  spectrum.nyquist = 0.5 * sample_rate;
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<double> segment(length);
  std::vector<std::complex<double>> transform;
  std::size_t count = 0;
  for (std::size_t start = 0; start + length <= n; start += step, ++count) {
    double mean = 0.0;
    if (options.detrend_mean) {
      for (std::size_t i = 0; i < length; ++i) mean += samples[start + i];
      mean /= static_cast<double>(length);
    }
    for (std::size_t i = 0; i < length; ++i) {
      segment[i] = (samples[start + i] - mean) * window[i];
    }
    fft.fwd(transform, segment);
    for (std::size_t k = 0; k < bins; ++k) spectrum.psd[k] += std::norm(transform[k]);
  }
  // Density scaling |X|^2 / (fs sum w^2), averaged over segments; every bin but DC and (for
  // even lengths) Nyquist doubled to fold the negative frequencies in.
  const double scale = 1.0 / (sample_rate * window_power * static_cast<double>(count));
  for (std::size_t k = 0; k < bins; ++k) {
    const bool unpaired = k == 0 || (length % 2 == 0 && k == length / 2);
    spectrum.psd[k] *= scale * (unpaired ? 1.0 : 2.0);
  }
  return spectrum;
}

const Spectrum& SpectrumCache::Get(std::span<const double> samples, double sample_rate) {
  for (const Entry& e : entries_) {
    if (e.data == samples.data() && e.size == samples.size() && e.sample_rate == sample_rate) {
      return e.spectrum;
    }
  }
  entries_.push_back({samples.data(), samples.size(), sample_rate, Welch(samples, sample_rate)});
  return entries_.back().spectrum;
}

double BandIntegral(const Spectrum& spectrum, double f_low, double f_high) {
  // Bin k stands for [(k - 1/2) df, (k + 1/2) df] clipped to [0, Nyquist] and holds the power
  // psd[k] df spread evenly over that interval; the clipped DC and Nyquist bins are thus
  // denser, and the integral over [0, Nyquist] is exactly sum(psd) df.
  const double df = spectrum.df;
  const std::size_t bins = spectrum.psd.size();
  if (bins == 0 || !(f_high > f_low)) return 0.0;
  const double top = spectrum.nyquist > 0.0 ? spectrum.nyquist : static_cast<double>(bins - 1) * df;
  double total = 0.0;
  for (std::size_t k = 0; k < bins; ++k) {
    const double centre = static_cast<double>(k) * df;
    const double lo = std::max(0.0, centre - 0.5 * df);
    const double hi = std::min(top, centre + 0.5 * df);
    const double overlap = std::min(hi, f_high) - std::max(lo, f_low);
    if (overlap > 0.0) total += spectrum.psd[k] * df * overlap / (hi - lo);
  }
  return total;
}

}  // namespace sprung::sim
