// What a bayesian study's surrogate model forecast beside what the evaluations then gave, for
// the dashboard's and the report's surrogate section:
//
//   {"points": [{"eval_id", "generation", "observed": [per objective] or null (failed),
//                "mean": [...], "sd": [...]}],               // eval_id order
//    "calibration": [{"name", "forecasts", "within_95", "coverage", "rmse", "rms_sd"}]}
//
// per objective, over the forecasts whose evaluation succeeded: how many fell within the
// 95 % interval (|observed - mean| <= 1.96 sd), that as a fraction, the root mean square of
// observed - mean, and of the forecast sds. A model that knows its error has coverage near
// 0.95 and rmse near rms_sd; coverage well below means it is overconfident. Null figures
// when no forecast succeeded; "points" is empty for studies without forecasts (every
// algorithm but bayesian).
//
// Fed one evaluation at a time, like ConvergenceAccumulator, so a caller following a running
// study adds only the rows stored since its last look. Not thread-safe.
#ifndef SPRUNG_COORDINATOR_HTTP_VIEW_SURROGATE_VIEW_H_
#define SPRUNG_COORDINATOR_HTTP_VIEW_SURROGATE_VIEW_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "nlohmann/json.hpp"
#include "sprung/v1/studies.pb.h"

namespace sprung::view {

class SurrogateAccumulator {
 public:
  explicit SurrogateAccumulator(const v1::StudySpec& spec);
  void Add(const v1::StoredEvaluation& evaluation);
  nlohmann::json ToJson() const;

 private:
  struct Forecast {
    int64_t eval_id = 0;
    int generation = 0;
    std::optional<std::vector<double>> observed;  // unset: the evaluation failed
    std::vector<double> mean;
    std::vector<double> sd;
  };
  std::vector<std::string> names_;
  std::vector<Forecast> forecasts_;
};

}  // namespace sprung::view

#endif  // SPRUNG_COORDINATOR_HTTP_VIEW_SURROGATE_VIEW_H_
