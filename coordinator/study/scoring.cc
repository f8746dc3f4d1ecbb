#include "coordinator/study/scoring.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace sprung::coordinator {
namespace {

// The finite value of metric `name`, or false after writing why not into `error`.
bool FiniteMetric(const std::map<std::string, double>& metrics, const char* what,
                  const std::string& name, double* value, std::string* error) {
  const auto it = metrics.find(name);
  if (it == metrics.end() || !std::isfinite(it->second)) {
    *error = absl::StrCat(what, " ", name, " is not finite");
    return false;
  }
  *value = it->second;
  return true;
}

}  // namespace

Scored ScoreMetrics(const StudyPlan& plan, const ObjectiveScaling& scaling,
                    const std::map<std::string, double>& metrics) {
  Scored s;
  for (size_t j = 0; j < plan.objectives.size() && s.result.ok; ++j) {
    double v = 0.0;
    s.result.ok = FiniteMetric(metrics, "objective", plan.objectives[j].name, &v, &s.error);
    if (!s.result.ok) break;
    s.result.objectives.push_back(scaling.ToAlgorithm(j, v));
    s.objectives.push_back(v);
  }
  for (size_t k = 0; k < plan.constraints.size() && s.result.ok; ++k) {
    const ConstraintDef& c = plan.constraints[k];
    double v = 0.0;
    s.result.ok = FiniteMetric(metrics, "constraint", c.name, &v, &s.error);
    if (!s.result.ok) break;
    s.result.violations.push_back(c.less_equal ? std::max(0.0, v - c.bound)
                                               : std::max(0.0, c.bound - v));
    s.constraints.push_back(v);
  }
  if (!s.result.ok) {
    s.result.objectives.clear();
    s.result.violations.clear();
    s.objectives.clear();
    s.constraints.clear();
  }
  return s;
}

}  // namespace sprung::coordinator
