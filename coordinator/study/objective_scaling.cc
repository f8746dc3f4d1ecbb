#include "coordinator/study/objective_scaling.h"

#include <cmath>

namespace sprung::coordinator {

ObjectiveScaling::ObjectiveScaling(const std::vector<ObjectiveDef>& objectives,
                                   std::vector<double> nominal) {
  rules_.resize(objectives.size());
  for (size_t i = 0; i < objectives.size(); ++i) {
    rules_[i].maximize = objectives[i].maximize;
    rules_[i].normalize = objectives[i].normalize_by_nominal;
    if (i < nominal.size()) rules_[i].nominal = nominal[i];
  }
}

double ObjectiveScaling::ToAlgorithm(size_t i, double raw) const {
  const Rule& r = rules_[i];
  double v = r.maximize ? -raw : raw;
  if (r.normalize) v /= std::fabs(r.nominal);
  return v;
}

double ObjectiveScaling::ToRaw(size_t i, double v) const {
  const Rule& r = rules_[i];
  if (r.normalize) v *= std::fabs(r.nominal);
  return r.maximize ? -v : v;
}

double ObjectiveScaling::SpreadToRaw(size_t i, double spread) const {
  const Rule& r = rules_[i];
  return r.normalize ? spread * std::fabs(r.nominal) : spread;
}

}  // namespace sprung::coordinator
