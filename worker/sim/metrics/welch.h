// Welch's averaged periodogram: one-sided power spectral density of a real signal.
// Pure function; thread-safe.
#ifndef SPRUNG_WORKER_SIM_METRICS_WELCH_H_
#define SPRUNG_WORKER_SIM_METRICS_WELCH_H_

#include <cstddef>
#include <span>
#include <vector>

namespace sprung::sim {

struct WelchOptions {
  std::size_t segment_length = 0;  // samples; 0: the largest power of two <= n/4 (min 16)
  double overlap = 0.5;            // fraction of a segment shared with the next
  bool detrend_mean = true;        // remove each segment's mean
};

struct Spectrum {
  double df = 0.0;                 // Hz between bins; bin k is at k * df
  std::vector<double> psd;         // one-sided PSD in units^2 / Hz, bins 0 .. N/2
  double nyquist = 0.0;            // Hz, sample_rate / 2; 0: (psd.size() - 1) * df
};

// REQUIRES: samples.size() >= 16, sample_rate > 0. Hann window, density scaling, so that
// sum(psd) * df equals the mean-square of the (detrended) signal.
Spectrum Welch(std::span<const double> samples, double sample_rate,
               const WelchOptions& options = {});

// Welch spectra shared by the metrics of one candidate: a record's window is transformed once,
// however many psd_band metrics read it (bands of one output are the usual request). Keyed by
// the samples' address and length and the rate, so it is valid only while the records it saw
// are alive and unchanged: one cache per evaluated candidate. Not thread-safe.
class SpectrumCache {
 public:
  // Welch(samples, sample_rate) with the default options, computed on the first call.
  const Spectrum& Get(std::span<const double> samples, double sample_rate);

 private:
  struct Entry {
    const double* data;
    std::size_t size;
    double sample_rate;
    Spectrum spectrum;
  };
  std::vector<Entry> entries_;  // a handful per candidate: a linear search
};

// Integral of the PSD over [f_low, f_high] Hz, bins weighted by their overlap with the band.
double BandIntegral(const Spectrum& spectrum, double f_low, double f_high);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_METRICS_WELCH_H_
