#include "coordinator/identification/testing/synthetic.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/random.h"
#include "common/status_macros.h"
#include "worker/sim/evaluate.h"

namespace sprung::coordinator::identification {

std::vector<double> BandLimitedNoise(int n, double sample_rate, double f_low, double f_high,
                                     double rms, std::uint64_t seed, int count) {
  Random random(seed);
  std::vector<double> f(count), phase(count);
  for (int i = 0; i < count; ++i) {
    f[i] = f_low * std::pow(f_high / f_low, count > 1 ? i / (count - 1.0) : 0.0);
    phase[i] = 2.0 * M_PI * random.UniformReal();
  }
  std::vector<double> y(n, 0.0);
  double sq = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = k / sample_rate;
    for (int i = 0; i < count; ++i) y[k] += std::sin(2.0 * M_PI * f[i] * t + phase[i]);
    sq += y[k] * y[k];
  }
  const double scale = sq > 0 ? rms / std::sqrt(sq / n) : 0.0;
  for (double& v : y) v *= scale;
  return y;
}

absl::StatusOr<Record> SimulateRecord(
    const sim::ModelSpec& truth,
    const std::vector<std::pair<std::string, std::vector<double>>>& inputs,
    const std::vector<std::string>& outputs, const SyntheticOptions& options,
    const std::string& name) {
  if (inputs.empty()) return absl::InvalidArgumentError("inputs: none");
  const int n = static_cast<int>(inputs[0].second.size());
  Record record;
  record.name = name;
  for (int k = 0; k < n; ++k) record.time.push_back(k / options.sample_rate);
  sim::EvaluateInput input;
  input.model = truth;
  sim::ScenarioSpec s;
  s.name = name;
  s.sample_rate = options.sample_rate;
  // Half a sample past the last one, so that the run records all n samples (a duration of
  // (n - 0.5) / fs stopped one short, and the last sample was a copy of the one before).
  s.duration = (n + 0.5) / options.sample_rate;
  s.excitation = {"step", {{"height", 0.0}}, "", {}, {}};
  for (const auto& [channel, values] : inputs) {
    s.channels[channel] = {"series", {}, "", record.time, values};
    record.columns[channel] = values;
  }
  input.scenarios.push_back(s);
  for (const std::string& o : outputs) input.series.push_back({name, o});
  SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<sim::PreparedRequest> prepared, sim::Prepare(input));
  const sim::CandidateResult r = prepared->Evaluate({"truth", {}});
  if (r.status != sim::EvaluationStatus::kOk) {
    return absl::InternalError(absl::StrCat("truth model failed: ", r.message));
  }
  Random random(options.seed);
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    std::vector<double> y = r.series[o].values;
    y.resize(n, y.empty() ? 0.0 : y.back());
    double sq = 0.0;
    for (double v : y) sq += v * v;
    const double sigma = options.noise * std::sqrt(sq / n);
    for (double& v : y) v += sigma * random.Normal();
    record.columns[outputs[o]] = std::move(y);
  }
  return record;
}

}  // namespace sprung::coordinator::identification
