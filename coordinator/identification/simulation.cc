#include "coordinator/identification/simulation.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "worker/sim/evaluate.h"
#include "worker/sim/metrics/welch.h"

namespace sprung::coordinator::identification {
namespace {

const Record& FindRecord(const IdentificationProblem& p, const std::string& name) {
  for (const Record& r : p.records) {
    if (r.name == name) return r;
  }
  SPRUNG_CHECK(false);
  return p.records[0];
}

double Interval(const Record& r) {
  return (r.time.back() - r.time.front()) / static_cast<double>(r.time.size() - 1);
}

// y at fractional sample position s (linear; held at the ends).
double At(const std::vector<double>& y, double s) {
  if (s <= 0.0) return y.front();
  const double last = static_cast<double>(y.size() - 1);
  if (s >= last) return y.back();
  const auto i = static_cast<std::size_t>(s);
  const double a = s - static_cast<double>(i);
  return y[i] + a * (y[i + 1] - y[i]);
}

double Mean(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x;
  return m / static_cast<double>(v.size());
}

double Variance(const std::vector<double>& v) {
  const double m = Mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::max(s / static_cast<double>(v.size()), 1e-300);
}

std::vector<double> LogPsd(const std::vector<double>& y, double fs, double f_low, double f_high) {
  const sim::Spectrum s = sim::Welch(y, fs);
  const double top = f_high > 0.0 ? f_high : fs / 2.0;
  double peak = 0.0;
  for (double p : s.psd) peak = std::max(peak, p);
  std::vector<double> out;
  for (std::size_t k = 1; k < s.psd.size(); ++k) {
    const double f = static_cast<double>(k) * s.df;
    if (f < f_low || f > top) continue;
    out.push_back(std::log10(std::max(s.psd[k], 1e-12 * peak + 1e-300)));
  }
  return out;
}

}  // namespace

absl::StatusOr<std::unique_ptr<Simulation>> Simulation::Create(
    const IdentificationProblem& problem, ModelUnderTest model) {
  std::unique_ptr<Simulation> s(new Simulation());
  s->problem_ = &problem;
  s->model_ = std::move(model);
  for (std::size_t i = 0; i < s->model_.parameters.size(); ++i) {
    const std::vector<std::string>& t = s->model_.parameters[i].targets;
    if (std::find(t.begin(), t.end(), kOutputDelayTarget) != t.end()) {
      s->delay_parameter_ = static_cast<int>(i);
    }
    if (std::find(t.begin(), t.end(), kInputLagTarget) != t.end()) {
      s->lag_parameter_ = static_cast<int>(i);
    }
  }
  auto input = std::make_shared<sim::EvaluateInput>();
  input->model = s->model_.model;
  std::vector<std::string> records = {problem.fit.record};
  if (problem.validation.record != problem.fit.record) records.push_back(problem.validation.record);
  // Every scenario records the mapped outputs, then the site deflection and force.
  std::vector<std::string> outputs;
  for (const ChannelMap& m : problem.outputs) outputs.push_back(m.target);
  if (!problem.sites.deflection_output.empty()) {
    s->deflection_series_ = static_cast<int>(outputs.size());
    outputs.push_back(problem.sites.deflection_output);
  }
  if (!problem.sites.force_output.empty()) {
    s->force_series_ = static_cast<int>(outputs.size());
    outputs.push_back(problem.sites.force_output);
  }
  s->series_per_scenario_ = static_cast<int>(outputs.size());
  std::vector<double> needed(records.size(), 0.0);
  for (const Segment* seg : {&problem.fit, &problem.validation}) {
    const int sc = seg->record == records[0] ? 0 : 1;
    const Record& r = FindRecord(problem, seg->record);
    const double end = seg->t_end > 0.0 ? seg->t_end : r.time.back() - r.time.front();
    needed[sc] = std::max(needed[sc], end);
  }
  for (std::size_t sc = 0; sc < records.size(); ++sc) {
    const Record& r = FindRecord(problem, records[sc]);
    const double dt = Interval(r);
    sim::ScenarioSpec scenario;
    scenario.name = r.name;
    scenario.sample_rate = 1.0 / dt;
    const int last = std::min(static_cast<int>(std::lround(needed[sc] / dt)),
                              static_cast<int>(r.time.size()) - 1);
    scenario.duration = (last + 1.5) * dt;
    scenario.excitation = {"step", {{"height", 0.0}}, "", {}, {}};
    // Levenberg-Marquardt differences the residual at a relative step of 1e-6; an adaptive
    // step sequence that changes with the parameters would put noise of the tolerance's size
    // into those differences.
    scenario.solver.method = "fixed";
    scenario.solver.max_step =
        problem.budget.max_step > 0.0 ? problem.budget.max_step : std::min(dt / 4, kAutoMaxStep);
    // Of the step RK4 can take at most: no longer than the bound, nor than a sample interval.
    scenario.solver.min_step = std::min(scenario.solver.max_step, dt) * kMinStepFraction;
    for (const ChannelMap& m : problem.inputs) {
      sim::ExcitationSpec e;
      e.type = "series";
      const std::vector<double>& col = r.columns.at(m.column);
      for (std::size_t k = 0; k < r.time.size(); ++k) {
        e.time.push_back(r.time[k] - r.time.front());
        e.values.push_back(m.scale * col[k] + m.offset);
      }
      scenario.channels[m.target] = std::move(e);
    }
    input->scenarios.push_back(std::move(scenario));
    for (const std::string& o : outputs) input->series.push_back({r.name, o});
    for (std::size_t c = 0; c < problem.constraints.size(); ++c) {
      sim::MetricSpec m = problem.constraints[c].metric;
      m.name = absl::StrCat("constraint ", c, " on ", r.name);
      m.scenario = r.name;
      input->metrics.push_back(std::move(m));
    }
  }
  s->records_ = static_cast<int>(records.size());
  // Prepare once here so that a model the effects broke is refused before any evaluation.
  SPRUNG_RETURN_IF_ERROR(sim::Prepare(*input).status());
  s->input_ = std::move(input);
  for (const Segment* seg : {&problem.fit, &problem.validation}) {
    const Record& r = FindRecord(problem, seg->record);
    const double dt = Interval(r);
    Window w;
    w.scenario = seg->record == records[0] ? 0 : 1;
    w.sample_rate = 1.0 / dt;
    w.begin = static_cast<int>(std::lround(seg->t_start / dt));
    const double end = seg->t_end > 0.0 ? seg->t_end : r.time.back() - r.time.front();
    w.end = std::min(static_cast<int>(std::lround(end / dt)) + 1, static_cast<int>(r.time.size()));
    for (const ChannelMap& m : problem.outputs) {
      const std::vector<double>& col = r.columns.at(m.column);
      std::vector<double> y;
      for (int k = w.begin; k < w.end; ++k) y.push_back(m.scale * col[k] + m.offset);
      w.measured.push_back(std::move(y));
    }
    s->windows_.push_back(std::move(w));
  }
  return s;
}

std::shared_ptr<const sim::EvaluateInput> Simulation::LaggedInput(double tau) const {
  if (!(tau > 0.0)) return input_;
  auto lagged = std::make_shared<sim::EvaluateInput>(*input_);
  for (sim::ScenarioSpec& scenario : lagged->scenarios) {
    auto it = scenario.channels.find(problem_->sites.lag_input);
    if (it == scenario.channels.end() || it->second.values.empty()) continue;
    // First-order lag y' = (u - y) / tau from rest at the first sample, exact for u held over
    // each sample interval.
    std::vector<double>& u = it->second.values;
    const std::vector<double>& t = it->second.time;
    double y = u[0];
    for (std::size_t k = 1; k < u.size(); ++k) {
      const double a = std::exp(-(t[k] - t[k - 1]) / tau);
      y = a * y + (1.0 - a) * u[k];
      u[k] = y;
    }
  }
  return lagged;
}

absl::StatusOr<std::vector<Outcome>> Simulation::Evaluate(
    const std::vector<Eigen::VectorXd>& points, const std::vector<sim::Candidate>& candidates,
    Evaluator& evaluator, const EvaluateControl& control) const {
  if (lag_parameter_ < 0) return evaluator.Evaluate({"identification", input_}, candidates, control);
  // The lag changes the input itself, so the points go in one job per distinct lag, the jobs
  // evaluated concurrently (the evaluator shares its workers between them).
  std::vector<double> lags;
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double tau = points[i][lag_parameter_];
    std::size_t g = std::find(lags.begin(), lags.end(), tau) - lags.begin();
    if (g == lags.size()) {
      lags.push_back(tau);
      members.emplace_back();
    }
    members[g].push_back(i);
  }
  std::vector<absl::StatusOr<std::vector<Outcome>>> results(lags.size(),
                                                            absl::UnknownError("not run"));
  std::vector<std::thread> threads;
  for (std::size_t g = 0; g < lags.size(); ++g) {
    threads.emplace_back([&, g] {
      std::vector<sim::Candidate> group;
      for (std::size_t i : members[g]) group.push_back(candidates[i]);
      results[g] = evaluator.Evaluate({"identification", LaggedInput(lags[g])}, group, control);
    });
  }
  for (std::thread& t : threads) t.join();
  std::vector<Outcome> outcomes(points.size());
  for (std::size_t g = 0; g < lags.size(); ++g) {
    SPRUNG_RETURN_IF_ERROR(results[g].status());
    for (std::size_t m = 0; m < members[g].size(); ++m) {
      outcomes[members[g][m]] = std::move((*results[g])[m]);
    }
  }
  return outcomes;
}

bool Simulation::Limits(const sim::CandidateResult& r, PointResponse* p) const {
  const std::size_t data = static_cast<std::size_t>(p->residual.size());
  p->residual.conservativeResize(static_cast<int>(data + problem_->constraints.size()));
  for (std::size_t c = 0; c < problem_->constraints.size(); ++c) {
    const OutputLimit& limit = problem_->constraints[c];
    // The worst record decides: the largest value for an upper limit, the smallest for a lower.
    double worst = limit.at_least ? INFINITY : -INFINITY;
    for (int sc = 0; sc < records_; ++sc) {
      const auto it = r.metrics.find(
          absl::StrCat("constraint ", c, " on ", input_->scenarios[sc].name));
      if (it == r.metrics.end() || !std::isfinite(it->second)) return false;
      worst = limit.at_least ? std::min(worst, it->second) : std::max(worst, it->second);
    }
    const double violation =
        limit.at_least ? std::max(0.0, limit.bound - worst) : std::max(0.0, worst - limit.bound);
    const double scale = limit.bound != 0.0 ? std::abs(limit.bound) : 1.0;
    p->limit_values.push_back(worst);
    p->limit_violations.push_back(violation);
    p->residual[static_cast<int>(data + c)] = limit.weight * violation / scale;
  }
  return true;
}

int Simulation::residual_size() const {
  return DataSize() + static_cast<int>(problem_->constraints.size());
}

int Simulation::DataSize() const {
  const Window& w = windows_[0];
  if (problem_->domain == FitDomain::kTime) {
    return static_cast<int>(w.measured.size()) * (w.end - w.begin);
  }
  int n = 0;
  for (const std::vector<double>& y : w.measured) {
    n += static_cast<int>(LogPsd(y, w.sample_rate, problem_->f_low, problem_->f_high).size());
  }
  return n;
}

double Simulation::Score(const Window& w, const std::vector<std::vector<double>>& simulated,
                         Eigen::VectorXd* residual) const {
  double total_weight = 0.0;
  for (const ChannelMap& m : problem_->outputs) total_weight += m.weight;
  std::vector<double> entries;
  for (std::size_t o = 0; o < w.measured.size(); ++o) {
    const double share = problem_->outputs[o].weight / total_weight;
    const std::vector<double>& meas = w.measured[o];
    if (problem_->domain == FitDomain::kTime) {
      const double norm = std::sqrt(share / (Variance(meas) * static_cast<double>(meas.size())));
      for (std::size_t k = 0; k < meas.size(); ++k) {
        entries.push_back(norm * (simulated[o][k] - meas[k]));
      }
    } else {
      const std::vector<double> lm =
          LogPsd(meas, w.sample_rate, problem_->f_low, problem_->f_high);
      const std::vector<double> ls =
          LogPsd(simulated[o], w.sample_rate, problem_->f_low, problem_->f_high);
      const double norm = std::sqrt(share / static_cast<double>(std::max<std::size_t>(1, lm.size())));
      for (std::size_t k = 0; k < lm.size(); ++k) entries.push_back(norm * (ls[k] - lm[k]));
    }
  }
  double sum = 0.0;
  for (double e : entries) sum += e * e;
  if (residual != nullptr) residual->operator=(Eigen::Map<Eigen::VectorXd>(entries.data(), entries.size()));
  return std::sqrt(sum);
}

absl::StatusOr<std::vector<PointResponse>> Simulation::Run(
    const std::vector<Eigen::VectorXd>& points, Evaluator& evaluator,
    const EvaluateControl& control, bool keep_series) const {
  std::vector<sim::Candidate> candidates;
  for (std::size_t i = 0; i < points.size(); ++i) {
    sim::Candidate c;
    c.id = absl::StrCat("p", i);
    for (std::size_t j = 0; j < model_.parameters.size(); ++j) {
      const FitParameter& fp = model_.parameters[j];
      for (const std::string& t : fp.targets.empty() ? std::vector<std::string>{fp.name} : fp.targets) {
        if (!IsEngineTarget(t)) c.parameters[t] = points[i][static_cast<int>(j)];
      }
    }
    candidates.push_back(std::move(c));
  }
  SPRUNG_ASSIGN_OR_RETURN(std::vector<Outcome> outcomes,
                          Evaluate(points, candidates, evaluator, control));
  std::vector<PointResponse> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const sim::CandidateResult& r = outcomes[i].result;
    PointResponse& p = out[i];
    p.worker = outcomes[i].worker;
    p.sim_seconds = r.sim_seconds;
    if (r.status != sim::EvaluationStatus::kOk) {
      p.message = r.message.empty() ? "evaluation failed" : r.message;
      continue;
    }
    const double delay = delay_parameter_ >= 0 ? points[i][delay_parameter_] : 0.0;
    std::vector<std::vector<double>> windows[2];
    bool short_series = false;
    for (int wi = 0; wi < 2; ++wi) {
      const Window& w = windows_[wi];
      const int first = w.scenario * series_per_scenario_;
      for (int o = 0; o < series_per_scenario_; ++o) {
        const std::vector<double>& y = r.series[first + o].values;
        if (static_cast<int>(y.size()) < w.end) short_series = true;
        std::vector<double> cut;
        if (short_series) break;
        // The model's response delayed by `delay`: y(t - delay).
        const double shift = delay * w.sample_rate;
        for (int k = w.begin; k < w.end; ++k) {
          cut.push_back(shift == 0.0 ? y[k] : At(y, static_cast<double>(k) - shift));
        }
        windows[wi].push_back(std::move(cut));
      }
    }
    if (short_series) {
      p.message = "the simulation returned fewer samples than the window";
      continue;
    }
    const std::size_t mapped = problem_->outputs.size();
    std::vector<std::vector<double>> fit(windows[0].begin(), windows[0].begin() + mapped);
    std::vector<std::vector<double>> val(windows[1].begin(), windows[1].begin() + mapped);
    p.fit_error = Score(windows_[0], fit, &p.residual);
    p.validation_error = Score(windows_[1], val, nullptr);
    p.ok = std::isfinite(p.fit_error) && std::isfinite(p.validation_error);
    if (!p.ok) p.message = "non-finite error";
    if (p.ok && !problem_->constraints.empty()) {
      p.ok = Limits(r, &p);
      if (!p.ok) p.message = "a constraint's metric is not finite";
    }
    if (keep_series) {
      if (deflection_series_ >= 0) p.deflection = windows[0][deflection_series_];
      if (force_series_ >= 0) p.force = windows[0][force_series_];
      p.fit_outputs = std::move(fit);
      p.validation_outputs = std::move(val);
    }
  }
  return out;
}

}  // namespace sprung::coordinator::identification
