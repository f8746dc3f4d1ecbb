#include "worker/sim/analysis/harmonic_drive.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "absl/strings/str_format.h"

namespace sprung::sim {

absl::Status HarmonicDriveOptions::Validate() const {
  if (transient_cycles < 0) {
    return absl::InvalidArgumentError(
        absl::StrFormat("transient_cycles = %d must be >= 0", transient_cycles));
  }
  if (cycles < 1)
    return absl::InvalidArgumentError(absl::StrFormat("cycles = %d must be >= 1", cycles));
  if (min_steps_per_cycle < 8) {
    return absl::InvalidArgumentError(
        absl::StrFormat("min_steps_per_cycle = %d must be >= 8", min_steps_per_cycle));
  }
  if (steps_per_rate < 1) {
    return absl::InvalidArgumentError(
        absl::StrFormat("steps_per_rate = %d must be >= 1", steps_per_rate));
  }
  if (!(max_steps >= 1.0)) {
    return absl::InvalidArgumentError(absl::StrFormat("max_steps = %g must be >= 1", max_steps));
  }
  return absl::OkStatus();
}

double StepsPerCycle(const ForceElement& element, double frequency_hz,
                     const HarmonicDriveOptions& options) {
  const double rate = element.InternalRate();
  double steps = options.min_steps_per_cycle;
  if (rate > 0.0 && std::isfinite(rate)) {
    // h = 1 / (f steps) <= 2 pi / (steps_per_rate rate).
    steps = std::max(
        steps, std::ceil(options.steps_per_rate * rate / (2.0 * std::numbers::pi * frequency_hz)));
  }
  return steps;
}

absl::Status DriveSine(const ForceElement& element, double amplitude, double frequency_hz,
                       const HarmonicDriveOptions& options,
                       const std::function<void(const DriveSample& s, bool analysed)>& on_step) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  if (!(amplitude > 0.0) || !std::isfinite(amplitude)) {
    return absl::InvalidArgumentError(absl::StrFormat("amplitude = %g must be > 0", amplitude));
  }
  if (!(frequency_hz > 0.0) || !std::isfinite(frequency_hz)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("frequency = %g Hz must be > 0", frequency_hz));
  }
  const double per_cycle = StepsPerCycle(element, frequency_hz, options);
  const int total_cycles = options.transient_cycles + options.cycles;
  if (per_cycle * total_cycles > options.max_steps) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "the drive at %g Hz needs %.3g internal steps (element internal rate %g 1/s); the limit "
        "is max_steps = %.3g",
        frequency_hz, per_cycle * total_cycles, element.InternalRate(), options.max_steps));
  }
  const auto steps = static_cast<std::int64_t>(per_cycle);
  const double w = 2.0 * std::numbers::pi * frequency_hz;
  const double h = 1.0 / (frequency_hz * per_cycle);
  const int n = element.StateSize();
  std::vector<double> y(n), tmp(n), k1(n), k2(n), k3(n), k4(n);
  if (n > 0) element.InitialState(y.data());
  auto x_at = [&](double t) { return amplitude * std::sin(w * t); };
  auto v_at = [&](double t) { return amplitude * w * std::cos(w * t); };
  auto derivative = [&](double t, const double* s, double* ds) {
    element.StateDerivative(x_at(t), v_at(t), s, ds);
  };
  for (int cycle = 0; cycle < total_cycles; ++cycle) {
    const bool analysed = cycle >= options.transient_cycles;
    for (std::int64_t k = 0; k < steps; ++k) {
      // Time from integer counts, so that cycle ends land exactly on whole periods.
      const double t0 = (static_cast<double>(cycle) * per_cycle + static_cast<double>(k)) * h;
      const double t1 = (static_cast<double>(cycle) * per_cycle + static_cast<double>(k + 1)) * h;
      if (n > 0) {
        const double tm = 0.5 * (t0 + t1);
        derivative(t0, y.data(), k1.data());
        for (int i = 0; i < n; ++i) tmp[i] = y[i] + 0.5 * h * k1[i];
        derivative(tm, tmp.data(), k2.data());
        for (int i = 0; i < n; ++i) tmp[i] = y[i] + 0.5 * h * k2[i];
        derivative(tm, tmp.data(), k3.data());
        for (int i = 0; i < n; ++i) tmp[i] = y[i] + h * k3[i];
        derivative(t1, tmp.data(), k4.data());
        for (int i = 0; i < n; ++i) y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        element.AfterStep(x_at(t1), v_at(t1), y.data());
      }
      DriveSample s;
      s.t = t1;
      s.x = x_at(t1);
      s.v = v_at(t1);
      s.state = n > 0 ? y.data() : nullptr;
      s.force = element.Force(s.x, s.v, s.state);
      on_step(s, analysed);
    }
  }
  return absl::OkStatus();
}

}  // namespace sprung::sim
