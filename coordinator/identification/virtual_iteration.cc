#include "coordinator/identification/virtual_iteration.h"

#include <cmath>
#include <complex>

#include "Eigen/Dense"
#include "absl/strings/str_cat.h"
#include "common/random.h"
#include "common/status_macros.h"
#include "unsupported/Eigen/FFT"

namespace sprung::coordinator::identification {
namespace {

using Complex = std::complex<double>;
using CMatrix = Eigen::MatrixXcd;

// Simulates the model with `inputs` as series on its channels; returns the outputs.
absl::StatusOr<std::vector<std::vector<double>>> Run(const VirtualIterationProblem& p,
                                                     const std::vector<std::vector<double>>& inputs,
                                                     Evaluator& evaluator,
                                                     const EvaluateControl& control) {
  const int n = static_cast<int>(inputs[0].size());
  auto input = std::make_shared<sim::EvaluateInput>();
  input->model = p.model;
  sim::ScenarioSpec s;
  s.name = "vi";
  s.sample_rate = p.sample_rate;
  s.duration = (n - 0.5) / p.sample_rate;
  s.excitation = {"step", {{"height", 0.0}}, "", {}, {}};
  std::vector<double> time(n);
  for (int k = 0; k < n; ++k) time[k] = k / p.sample_rate;
  for (std::size_t c = 0; c < p.inputs.size(); ++c) {
    s.channels[p.inputs[c]] = {"series", {}, "", time, inputs[c]};
  }
  input->scenarios.push_back(std::move(s));
  for (const std::string& o : p.outputs) input->series.push_back({"vi", o});
  SPRUNG_ASSIGN_OR_RETURN(std::vector<Outcome> out,
                          evaluator.Evaluate({"virtual-iteration", input}, {{"vi", {}}}, control));
  const sim::CandidateResult& r = out[0].result;
  if (r.status != sim::EvaluationStatus::kOk) {
    return absl::FailedPreconditionError(absl::StrCat("simulation failed: ", r.message));
  }
  std::vector<std::vector<double>> y;
  for (const sim::TimeSeries& ts : r.series) {
    std::vector<double> v = ts.values;
    v.resize(n, v.empty() ? 0.0 : v.back());
    y.push_back(std::move(v));
  }
  return y;
}

// H1 FRF per bin of a `segment`-point grid: H(f) = S_yu S_uu^-1 (outputs x inputs).
std::vector<CMatrix> EstimateFrf(const std::vector<std::vector<double>>& u,
                                 const std::vector<std::vector<double>>& y, int segment) {
  const int m = static_cast<int>(u.size()), q = static_cast<int>(y.size());
  const int bins = segment / 2 + 1;
  std::vector<CMatrix> suu(bins, CMatrix::Zero(m, m)), syu(bins, CMatrix::Zero(q, m));
  Eigen::FFT<double> fft;
  const int n = static_cast<int>(u[0].size());
  std::vector<double> window(segment);
  for (int k = 0; k < segment; ++k) window[k] = 0.5 - 0.5 * std::cos(2 * M_PI * k / segment);
  const auto spectrum = [&](const std::vector<double>& x, int start) {
    std::vector<double> seg(segment);
    for (int k = 0; k < segment; ++k) seg[k] = window[k] * x[start + k];
    std::vector<Complex> f;
    fft.fwd(f, seg);
    return f;
  };
  for (int start = 0; start + segment <= n; start += segment / 2) {
    std::vector<std::vector<Complex>> fu, fy;
    for (const auto& x : u) fu.push_back(spectrum(x, start));
    for (const auto& x : y) fy.push_back(spectrum(x, start));
    for (int b = 0; b < bins; ++b) {
      for (int i = 0; i < m; ++i) {
        for (int j = 0; j < m; ++j) suu[b](i, j) += fu[i][b] * std::conj(fu[j][b]);
        for (int o = 0; o < q; ++o) syu[b](o, i) += fy[o][b] * std::conj(fu[i][b]);
      }
    }
  }
  std::vector<CMatrix> h(bins);
  for (int b = 0; b < bins; ++b) h[b] = syu[b] * suu[b].completeOrthogonalDecomposition().pseudoInverse();
  return h;
}

double Rms(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return std::sqrt(s / std::max<std::size_t>(1, x.size()));
}

VirtualIterationStep Errors(int iteration, const std::vector<std::vector<double>>& target,
                            const std::vector<std::vector<double>>& y) {
  VirtualIterationStep s;
  s.iteration = iteration;
  double sum = 0.0;
  for (std::size_t o = 0; o < target.size(); ++o) {
    std::vector<double> d(target[o].size());
    for (std::size_t k = 0; k < d.size(); ++k) d[k] = target[o][k] - y[o][k];
    const double e = Rms(d) / std::max(Rms(target[o]), 1e-300);
    s.output_errors.push_back(e);
    sum += e * e;
  }
  s.error = std::sqrt(sum / static_cast<double>(target.size()));
  return s;
}

}  // namespace

absl::StatusOr<VirtualIterationResult> VirtualIteration(const VirtualIterationProblem& p,
                                                        Evaluator& evaluator,
                                                        const EvaluateControl& control,
                                                        const VirtualIterationObserver& on_step) {
  if (p.inputs.empty()) return absl::InvalidArgumentError("inputs: at least one channel");
  if (p.outputs.empty() || p.targets.size() != p.outputs.size()) {
    return absl::InvalidArgumentError("targets: one series per output is needed");
  }
  const int n = static_cast<int>(p.targets[0].size());
  for (std::size_t o = 0; o < p.targets.size(); ++o) {
    if (static_cast<int>(p.targets[o].size()) != n) {
      return absl::InvalidArgumentError(absl::StrCat("targets[", o, "]: has ", p.targets[o].size(),
                                                     " samples, targets[0] has ", n));
    }
  }
  if (!(p.sample_rate > 0) || n < 2 * p.segment || p.segment < 16) {
    return absl::InvalidArgumentError("sample_rate/segment: need sample_rate > 0 and at least two "
                                      "FRF segments of >= 16 samples");
  }
  const int m = static_cast<int>(p.inputs.size());
  // FRF from one run with independent white-noise inputs.
  Random random(p.seed);
  std::vector<std::vector<double>> noise(m, std::vector<double>(n));
  for (auto& ch : noise) {
    for (double& v : ch) v = p.noise_rms * random.Normal();
  }
  SPRUNG_ASSIGN_OR_RETURN(std::vector<std::vector<double>> noise_y, Run(p, noise, evaluator, control));
  const std::vector<CMatrix> h = EstimateFrf(noise, noise_y, p.segment);
  // The regularised inverse per FRF bin, then interpolated onto the record's frequency grid.
  std::vector<CMatrix> inverse;
  for (const CMatrix& hb : h) {
    const CMatrix a = hb.adjoint() * hb;
    const double scale = std::max(a.norm(), 1e-300);
    inverse.push_back((a + p.regularisation * scale * CMatrix::Identity(m, m)).ldlt().solve(hb.adjoint()));
  }
  const double f_high = p.f_high > 0 ? p.f_high : p.sample_rate / 2;
  const double df_frf = p.sample_rate / p.segment;
  VirtualIterationResult result;
  result.inputs.assign(m, std::vector<double>(n, 0.0));
  Eigen::FFT<double> fft;
  for (int it = 0;; ++it) {
    SPRUNG_ASSIGN_OR_RETURN(std::vector<std::vector<double>> y, Run(p, result.inputs, evaluator, control));
    result.steps.push_back(Errors(it, p.targets, y));
    if (on_step) on_step(result.steps.back());
    if (it == p.iterations) break;
    std::vector<std::vector<Complex>> e(p.outputs.size());
    for (std::size_t o = 0; o < p.outputs.size(); ++o) {
      std::vector<double> d(n);
      for (int k = 0; k < n; ++k) d[k] = p.targets[o][k] - y[o][k];
      fft.fwd(e[o], d);
    }
    std::vector<std::vector<Complex>> dx(m, std::vector<Complex>(n, 0.0));
    for (int b = 0; b <= n / 2; ++b) {
      const double f = b * p.sample_rate / n;
      if (f < p.f_low || f > f_high) continue;
      const double pos = f / df_frf;
      const int i0 = std::min(static_cast<int>(pos), static_cast<int>(inverse.size()) - 2);
      const double a = pos - i0;
      const CMatrix inv = (1 - a) * inverse[i0] + a * inverse[i0 + 1];
      Eigen::VectorXcd eb(p.outputs.size());
      for (std::size_t o = 0; o < p.outputs.size(); ++o) eb[static_cast<int>(o)] = e[o][b];
      const Eigen::VectorXcd xb = inv * eb;
      for (int c = 0; c < m; ++c) {
        dx[c][b] = xb[c];
        if (b > 0 && b < n - b) dx[c][n - b] = std::conj(xb[c]);
      }
    }
    for (int c = 0; c < m; ++c) {
      std::vector<double> step;
      fft.inv(step, dx[c]);
      for (int k = 0; k < n; ++k) result.inputs[c][k] += p.gain * step[k];
    }
  }
  return result;
}

}  // namespace sprung::coordinator::identification
