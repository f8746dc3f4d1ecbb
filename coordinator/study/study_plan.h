// StudyPlan: a validated study spec turned into what the runner needs, in plain types
// (coordinator/service builds it from the StudySpec proto). Immutable once built.
#ifndef SPRUNG_COORDINATOR_STUDY_STUDY_PLAN_H_
#define SPRUNG_COORDINATOR_STUDY_STUDY_PLAN_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/algorithms/algorithm.h"
#include "coordinator/identification/problem.h"
#include "coordinator/study/study_kinds.h"
#include "worker/sim/spec.h"

namespace sprung::coordinator {

struct ObjectiveDef {
  std::string name;          // also the metric's name in the evaluation input
  bool maximize = false;
  double weight = 1.0;
  bool normalize_by_nominal = false;
};

struct ConstraintDef {
  std::string name;          // also the metric's name in the evaluation input
  bool less_equal = true;    // metric <= bound (false: metric >= bound)
  double bound = 0.0;
};

using AlgorithmFactory = std::function<absl::StatusOr<std::unique_ptr<Algorithm>>()>;

// An NSGA-II, MIGA or Bayesian search. warm_start: finished studies of the same variables
// whose stored evaluations are given to the algorithm (Algorithm::Seed) before its first Ask.
struct SearchDef {
  std::vector<std::string> warm_start;
};

// An identification study (docs/identification.md): the runner runs the identification loop
// instead of an algorithm; the plan's input, problem and goals stay empty.
struct IdentificationDef {
  std::shared_ptr<const identification::IdentificationProblem> problem;
};

// What a study is, with what only that kind needs (study_kinds.h). The kinds that end with
// an analysis (weighting, DOE, sweep) are run by their algorithm first (study_finish.h).
using StudyKind = std::variant<SearchDef, WeightingDef, DoeDef, SweepDef, IdentificationDef>;

struct StudyPlan {
  std::string study_id;
  // Model, scenarios and every metric: one per objective and constraint (named after them)
  // plus the extra metrics the spec asked to record.
  std::shared_ptr<const sim::EvaluateInput> input;
  Problem problem;
  std::vector<ObjectiveDef> objectives;
  std::vector<ConstraintDef> constraints;
  AlgorithmFactory make_algorithm;
  int64_t max_evaluations = 0;       // 0: as many as the algorithm asks for
  int64_t evaluations_total = 0;     // expected evaluations, for progress and ETA
  int batch_size = 0;  // candidates per worker call; 0: automatic (dispatch/batch_size.h)
  // Hypervolume reference in the algorithm's space (objectives minimised, maximised ones
  // negated, normalised ones divided by the nominal value). Empty: derived from the first
  // generation (worst successful value of each objective plus 10 % of its range).
  std::vector<double> reference_point;

  StudyKind kind;
  // Set when the chosen designs are checked on other scenarios at the end, after any kind
  // run by an algorithm.
  std::optional<ValidationDef> validation;

  // The kind's definition, or null when the study is of another kind.
  const SearchDef* search() const { return std::get_if<SearchDef>(&kind); }
  const WeightingDef* weighting() const { return std::get_if<WeightingDef>(&kind); }
  const DoeDef* doe() const { return std::get_if<DoeDef>(&kind); }
  const SweepDef* sweep() const { return std::get_if<SweepDef>(&kind); }
  const IdentificationDef* identification() const { return std::get_if<IdentificationDef>(&kind); }
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_STUDY_PLAN_H_
