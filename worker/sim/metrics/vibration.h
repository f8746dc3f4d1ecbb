// ISO 2631-1 vibration figures of an already weighted acceleration record a_w sampled at fs:
// RMS, running RMS and MTVV, VDV, crest factor; and the factors of the total value a_v.
// Pure functions; thread-safe. metric.cc applies the weighting (weighting_filter.h) first.
#ifndef SPRUNG_WORKER_SIM_METRICS_VIBRATION_H_
#define SPRUNG_WORKER_SIM_METRICS_VIBRATION_H_

#include <span>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace sprung::sim {

// ISO 2631-1 6.3.1: the running RMS integration time for MTVV.
inline constexpr double kMtvvTau = 1.0;  // s

// sqrt(mean(a^2)). REQUIRES: !a.empty().
double Rms(std::span<const double> a);

// The exponential running RMS of ISO 2631-1 eq. (2),
//   a(t0) = [1/tau integral_{-inf}^{t0} a_w(t)^2 exp((t - t0) / tau) dt]^(1/2),
// discretised as the first-order recursion m_k = e m_{k-1} + (1 - e) a_k^2, e = exp(-1 /
// (fs tau)), m_{-1} = 0 (the measurement starts at the first sample). (1 - e) instead of 1 /
// (fs tau) makes a constant a_w^2 converge to exactly itself. REQUIRES: fs > 0, tau > 0.
std::vector<double> RunningRms(std::span<const double> a, double fs, double tau = kMtvvTau);

// Maximum transient vibration value: max of RunningRms(a, fs, 1 s). REQUIRES: !a.empty().
double Mtvv(std::span<const double> a, double fs);

// Fourth-power vibration dose value (sum a_k^4 / fs)^(1/4), m/s^1.75 for a_w in m/s^2
// (ISO 2631-1 eq. (5), rectangle rule). REQUIRES: fs > 0.
double Vdv(std::span<const double> a, double fs);

// max |a_k| / Rms(a); 0 for an all-zero record (no vibration, no peak). REQUIRES: !a.empty().
double CrestFactor(std::span<const double> a);

// Multiplying factors of the total value a_v = sqrt((kx a_xw)^2 + (ky a_yw)^2 + (kz a_zw)^2).
struct TotalValueFactors {
  // ISO 2631-1 7.2.3 health, seated, as the multi-island GA cab suspension paper uses them
  // (docs/references.md, 002).
  double kx = 1.4, ky = 1.4, kz = 1.0;
};

// "" or "health" -> 1.4, 1.4, 1; "comfort" -> 1, 1, 1 (8.2.3, seat surface translations);
// "kx,ky,kz" -> those three finite, non-negative numbers. INVALID_ARGUMENT otherwise.
absl::StatusOr<TotalValueFactors> ParseTotalValueFactors(std::string_view text);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_METRICS_VIBRATION_H_
