// For the identification tests (engine and io/): virtual iteration of one input of `model` from
// the `output` that band-limited noise on that input caused (1024 samples at 100 Hz, 1-12 Hz,
// 10 mm RMS, seed 5), five iterations corrected over 0.8-20 Hz; and the convergence every such
// run must show. Header-only.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_TESTING_VIRTUAL_ITERATION_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_TESTING_VIRTUAL_ITERATION_H_

#include <string>

#include "common/status_macros.h"
#include "coordinator/dispatch/in_process/in_process_evaluator.h"
#include "coordinator/identification/testing/synthetic.h"
#include "coordinator/identification/virtual_iteration.h"
#include "gtest/gtest.h"

namespace sprung::coordinator::identification::testing {

inline absl::StatusOr<VirtualIterationResult> IterateOnNoise(const sim::ModelSpec& model,
                                                             const std::string& input,
                                                             const std::string& output) {
  constexpr double kRate = 100.0;
  SyntheticOptions options;
  options.sample_rate = kRate;
  options.noise = 0.0;
  SPRUNG_ASSIGN_OR_RETURN(
      const Record target,
      SimulateRecord(model, {{input, BandLimitedNoise(1024, kRate, 1.0, 12.0, 0.01, 5)}},
                     {output}, options, "t"));
  VirtualIterationProblem p;
  p.model = model;
  p.sample_rate = kRate;
  p.inputs = {input};
  p.outputs = {output};
  p.targets = {target.columns.at(output)};
  p.iterations = 5;
  p.f_low = 0.8;
  p.f_high = 20.0;
  InProcessEvaluator evaluator(1);
  return VirtualIteration(p, evaluator);
}

// The response error falls with every iteration and ends below 2 % of the target's RMS.
inline void ExpectConvergesBelowTwoPercent(const VirtualIterationResult& r) {
  ASSERT_EQ(r.steps.size(), 6u);
  for (std::size_t i = 1; i < r.steps.size(); ++i) {
    EXPECT_LT(r.steps[i].error, r.steps[i - 1].error) << "iteration " << i;
  }
  EXPECT_LT(r.steps.back().error, 0.02);
}

}  // namespace sprung::coordinator::identification::testing

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_TESTING_VIRTUAL_ITERATION_H_
