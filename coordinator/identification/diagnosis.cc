#include "coordinator/identification/diagnosis.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "worker/sim/metrics/welch.h"

namespace sprung::coordinator::identification {
namespace {

std::vector<double> Derivative(const std::vector<double>& x, double fs) {
  std::vector<double> v(x.size(), 0.0);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, x.size() - 1);
    if (b > a) v[k] = (x[b] - x[a]) * fs / static_cast<double>(b - a);
  }
  return v;
}

double Rms(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  double s = 0.0, m = 0.0;
  for (double v : x) m += v;
  m /= static_cast<double>(x.size());
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size()));
}

}  // namespace

Diagnosis Diagnose(const Simulation& sim, const PointResponse& r) {
  Diagnosis d;
  const Window& w = sim.fit_window();
  d.sample_rate = w.sample_rate;
  d.measured = w.measured[0];
  d.simulated = r.fit_outputs[0];
  for (std::size_t k = 0; k < d.measured.size(); ++k) d.residual.push_back(d.simulated[k] - d.measured[k]);
  if (d.residual.size() >= 16) {
    const sim::Spectrum res = sim::Welch(d.residual, w.sample_rate);
    const sim::Spectrum meas = sim::Welch(d.measured, w.sample_rate);
    for (std::size_t k = 0; k < res.psd.size(); ++k) {
      d.frequency.push_back(static_cast<double>(k) * res.df);
      d.residual_psd.push_back(res.psd[k]);
      d.measured_psd.push_back(meas.psd[k]);
    }
  }
  d.deflection = r.deflection;
  if (!r.deflection.empty()) d.velocity = Derivative(r.deflection, w.sample_rate);
  d.validation_measured = sim.validation_window().measured[0];
  d.validation_simulated = r.validation_outputs[0];
  return d;
}

MotionScales Scales(const IdentificationProblem& problem, const Diagnosis& d,
                    const PointResponse& r) {
  MotionScales s;
  s.sample_interval = 1.0 / d.sample_rate;
  s.friction_velocity = problem.sites.friction_velocity;
  if (!d.deflection.empty()) {
    s.deflection_rms = std::max(Rms(d.deflection), 1e-9);
    double lowest = 0.0, highest = 0.0;
    for (double x : d.deflection) {
      lowest = std::min(lowest, x);
      highest = std::max(highest, x);
    }
    s.compression_max = -lowest;
    s.extension_max = highest;
    s.deflection_max = std::max(-lowest, highest);
    s.velocity_rms = std::max(Rms(d.velocity), 1e-9);
  }
  if (!r.force.empty()) s.force_rms = std::max(Rms(r.force), 1e-9);
  if (!problem.sites.command_output.empty()) {
    // The command is an input: any simulated series of it equals the measured channel, so the
    // scale is taken from the mapped input column directly.
    for (const ChannelMap& m : problem.inputs) {
      const Record* rec = nullptr;
      for (const Record& x : problem.records) {
        if (x.name == problem.fit.record) rec = &x;
      }
      if (rec != nullptr && m.target == "command") {
        std::vector<double> u;
        for (double v : rec->columns.at(m.column)) u.push_back(m.scale * v + m.offset);
        double sq = 0.0;
        for (double v : u) sq += v * v;
        s.command_rms = std::sqrt(sq / static_cast<double>(u.size()));
      }
    }
  }
  return s;
}

}  // namespace sprung::coordinator::identification
