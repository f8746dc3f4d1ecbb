// The study types beyond a plain NSGA-II / MIGA search, in plain types: weighting studies (Kaldas
// et al.), designed experiments (the quarter-car rig's full factorial), one-at-a-time sweeps and
// TOPSIS decisions (the sports-car study), and validation on other scenarios (the cab-matching
// study); docs/references.md, 000, 003, 004 and 002. coordinator/service builds them from the
// StudySpec; the runner's finishing step (study_finish.h) turns the stored evaluations into the
// analyses they describe.
#ifndef SPRUNG_COORDINATOR_STUDY_STUDY_KINDS_H_
#define SPRUNG_COORDINATOR_STUDY_STUDY_KINDS_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coordinator/analysis/doe_analysis.h"
#include "coordinator/analysis/doe_design.h"
#include "coordinator/analysis/response_optimizer.h"
#include "coordinator/analysis/sweep.h"
#include "coordinator/analysis/topsis.h"
#include "worker/sim/spec.h"

namespace sprung::coordinator {

// A TOPSIS decision over stored designs. Criteria name objectives, constraints or metrics
// (looked up in an evaluation's metrics first) or parameters.
struct DecisionDef {
  std::vector<analysis::TopsisCriterion> criteria;
  analysis::TopsisOptions options;
  bool from_front = true;        // false: every successful evaluation
  std::string sweep_parameter;   // non-empty: only the rows of that sweep axis
  int sweep_axis = -1;           // its index (the evaluations' island), -1 for all
  std::string spec_json;         // the decision as asked, stored with it
};

struct WeightingDef {
  std::vector<std::vector<double>> weights;  // per vector, one per objective
  std::vector<std::string> names;            // per vector
  // Dynamic stiffness of each optimum's top mount; empty frequencies: the model has none.
  std::vector<double> stiffness_frequencies_hz;
  double stiffness_amplitude = 1e-4;
};

struct ResponseGoalDef {
  int objective = 0;  // index into StudyPlan::objectives
  analysis::DesirabilityGoal goal = analysis::DesirabilityGoal::kMinimize;
  std::optional<double> lower, target, upper;
  double importance = 1.0;
};

struct DoeDef {
  analysis::Design design;  // runs in run order; run i is evaluation i
  analysis::DoeAnalysisOptions analysis;
  std::vector<ResponseGoalDef> goals;
};

struct SweepDef {
  std::vector<analysis::SweepAxis> axes;
  std::vector<analysis::SweepCandidate> candidates;  // candidate i is evaluation i
  std::optional<DecisionDef> decision;
};

struct ValidationCheckDef {
  std::string name;  // also the metric's name in the validation inputs
  bool less_equal = true;
  double bound = 0.0;
};

struct ValidationDef {
  enum class Designs { kBest, kFront, kTopsis };
  // One input per validation scenario: the model, that scenario alone, the metrics then the
  // checks' metrics.
  std::vector<std::shared_ptr<const sim::EvaluateInput>> inputs;
  std::vector<std::string> scenario_names;
  std::vector<std::string> metric_names;
  std::vector<ValidationCheckDef> checks;
  Designs designs = Designs::kBest;
  std::optional<DecisionDef> decision;  // kTopsis
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_STUDY_KINDS_H_
