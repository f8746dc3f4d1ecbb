// Request builders shared by the evaluate tests.
#ifndef SPRUNG_WORKER_SIM_EVALUATE_TEST_UTIL_H_
#define SPRUNG_WORKER_SIM_EVALUATE_TEST_UTIL_H_

#include <string>

#include "worker/sim/spec.h"

namespace sprung::sim::testing {

// A quarter car driven by a `frequency` Hz road sine of `amplitude` m for `duration` s at
// 1 kHz, with one max_abs metric of body_disp over the last 4 s.
inline EvaluateInput QuarterCarSine(double frequency, double amplitude, double duration) {
  EvaluateInput in;
  in.model.topology = "quarter_car";
  ScenarioSpec s;
  s.name = "sine";
  s.duration = duration;
  s.sample_rate = 1000.0;
  s.excitation.type = "sine";
  s.excitation.parameters = {{"amplitude", amplitude}, {"frequency", frequency}};
  in.scenarios.push_back(s);
  MetricSpec m;
  m.output = "body_disp";
  m.kind = "max_abs";
  m.t_start = duration - 4.0;
  in.metrics.push_back(m);
  return in;
}

inline Candidate MakeCandidate(std::string id, std::map<std::string, double> parameters) {
  Candidate c;
  c.id = std::move(id);
  c.parameters = std::move(parameters);
  return c;
}

}  // namespace sprung::sim::testing

#endif  // SPRUNG_WORKER_SIM_EVALUATE_TEST_UTIL_H_
