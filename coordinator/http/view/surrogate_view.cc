#include "coordinator/http/view/surrogate_view.h"

#include <cmath>

namespace sprung::view {

namespace {

// The two-sided 95 % point of the standard normal distribution.
constexpr double kZ95 = 1.959963984540054;

nlohmann::json Numbers(const std::vector<double>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (double v : values) out.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json());
  return out;
}

bool AllFinite(const std::vector<double>& values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

SurrogateAccumulator::SurrogateAccumulator(const v1::StudySpec& spec) {
  for (const auto& o : spec.objectives()) names_.push_back(o.name());
}

void SurrogateAccumulator::Add(const v1::StoredEvaluation& e) {
  const size_t m = names_.size();
  if (!e.has_prediction() || static_cast<size_t>(e.prediction().mean_size()) != m ||
      static_cast<size_t>(e.prediction().sd_size()) != m) {
    return;
  }
  Forecast f;
  f.eval_id = e.eval_id();
  f.generation = e.generation();
  f.mean.assign(e.prediction().mean().begin(), e.prediction().mean().end());
  f.sd.assign(e.prediction().sd().begin(), e.prediction().sd().end());
  std::vector<double> observed(e.objectives().begin(), e.objectives().end());
  if (e.status() == "ok" && observed.size() == m && AllFinite(observed)) {
    f.observed = std::move(observed);
  }
  forecasts_.push_back(std::move(f));
}

nlohmann::json SurrogateAccumulator::ToJson() const {
  nlohmann::json points = nlohmann::json::array();
  for (const Forecast& f : forecasts_) {
    points.push_back({{"eval_id", f.eval_id},
                      {"generation", f.generation},
                      {"observed", f.observed ? Numbers(*f.observed) : nlohmann::json()},
                      {"mean", Numbers(f.mean)},
                      {"sd", Numbers(f.sd)}});
  }
  nlohmann::json calibration = nlohmann::json::array();
  for (size_t j = 0; j < names_.size(); ++j) {
    int64_t forecasts = 0;
    int64_t within = 0;
    double squared_error = 0.0;
    double squared_sd = 0.0;
    for (const Forecast& f : forecasts_) {
      if (!f.observed) continue;
      const double error = (*f.observed)[j] - f.mean[j];
      ++forecasts;
      if (std::abs(error) <= kZ95 * f.sd[j]) ++within;
      squared_error += error * error;
      squared_sd += f.sd[j] * f.sd[j];
    }
    const bool any = forecasts > 0;
    const double n = static_cast<double>(forecasts);
    calibration.push_back(
        {{"name", names_[j]},
         {"forecasts", forecasts},
         {"within_95", within},
         {"coverage", any ? nlohmann::json(within / n) : nlohmann::json()},
         {"rmse", any ? nlohmann::json(std::sqrt(squared_error / n)) : nlohmann::json()},
         {"rms_sd", any ? nlohmann::json(std::sqrt(squared_sd / n)) : nlohmann::json()}});
  }
  return {{"points", points}, {"calibration", calibration}};
}

}  // namespace sprung::view
