#include "coordinator/identification/noise_floor.h"

#include <algorithm>
#include <cmath>

#include "worker/sim/metrics/welch.h"

namespace sprung::coordinator::identification {
namespace {

double Variance(const std::vector<double>& x) {
  double m = 0.0, s = 0.0;
  for (double v : x) m += v;
  m /= static_cast<double>(x.size());
  for (double v : x) s += (v - m) * (v - m);
  return s / static_cast<double>(x.size());
}

double Median(std::vector<double> x) {
  std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
  return x[x.size() / 2];
}

}  // namespace

NoiseFloor EstimateNoiseFloor(const IdentificationProblem& problem, const Simulation& sim,
                              const PointResponse& response) {
  NoiseFloor floor;
  const Window& fit = sim.fit_window();
  const Window& validation = sim.validation_window();
  const std::size_t n = fit.measured.empty() ? 0 : fit.measured[0].size();
  if (problem.domain != FitDomain::kTime || n < 64) return floor;
  const double nyquist = 0.5 * fit.sample_rate;
  floor.f_low = 0.4 * nyquist;
  floor.f_high = 0.8 * nyquist;
  double total_weight = 0.0, sum = 0.0;
  for (std::size_t o = 0; o < fit.measured.size(); ++o) {
    std::vector<double> residual(n);
    for (std::size_t k = 0; k < n; ++k) residual[k] = response.fit_outputs[o][k] - fit.measured[o][k];
    const sim::Spectrum s = sim::Welch(residual, fit.sample_rate);
    std::vector<double> band, lower, upper;
    const double middle = 0.5 * (floor.f_low + floor.f_high);
    for (std::size_t k = 0; k < s.psd.size(); ++k) {
      const double f = static_cast<double>(k) * s.df;
      if (f < floor.f_low || f > floor.f_high) continue;
      band.push_back(s.psd[k]);
      (f < middle ? lower : upper).push_back(s.psd[k]);
    }
    if (lower.empty() || upper.empty()) return NoiseFloor{};
    floor.slope = std::max(floor.slope, Median(lower) / std::max(Median(upper), 1e-300));
    // Each Welch bin is about chi-square with 2 dof per segment (over its dof); its median sits
    // below its mean by (1 - 2 / (9 dof))^3 (Wilson-Hilferty).
    const double segment = 2.0 * static_cast<double>(s.psd.size() - 1);
    const double segments = std::max(1.0, 2.0 * static_cast<double>(n) / segment - 1.0);
    const double dof = 2.0 * segments;
    const double median_bias = std::pow(1.0 - 2.0 / (9.0 * dof), 3.0);
    const double variance = Median(band) / median_bias * nyquist;
    floor.rms.push_back(std::sqrt(variance));
    const double w = problem.outputs[o].weight;
    total_weight += w;
    sum += w * variance / std::max(Variance(validation.measured[o]), 1e-300);
  }
  floor.estimated = total_weight > 0.0;
  floor.upper_bound = floor.slope > 1.5;
  floor.error = floor.estimated ? std::sqrt(sum / total_weight) : 0.0;
  return floor;
}

}  // namespace sprung::coordinator::identification
