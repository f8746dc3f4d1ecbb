// What the plan builders of every study kind share (plan_*.cc in coordinator/service): number
// checks, status prefixes, parameter lookup, generation budgets, fixed designs and MIGA's
// options. Internal to coordinator/service; errors are INVALID_ARGUMENT naming the field
// (common/field_error.h). Pure functions; thread-safe.
#ifndef SPRUNG_COORDINATOR_SERVICE_PLAN_COMMON_H_
#define SPRUNG_COORDINATOR_SERVICE_PLAN_COMMON_H_

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "common/field_error.h"
#include "coordinator/algorithms/miga.h"
#include "coordinator/service/plan_builder.h"
#include "coordinator/study/fixed_design_algorithm.h"
#include "coordinator/study/study_plan.h"
#include "sprung/v1/studies.pb.h"
#include "worker/sim/models/compiled_model.h"
#include "worker/sim/spec.h"

namespace sprung::coordinator {

inline bool Finite(double v) { return std::isfinite(v); }

// The same status with `prefix` before its message.
inline absl::Status WithPrefix(const absl::Status& s, const std::string& prefix) {
  return absl::Status(s.code(), absl::StrCat(prefix, s.message()));
}

// The evaluations an iterative optimiser spends: all `total` when `budget` (max_evaluations) is
// 0, else the fewer of `total` and the whole generations of `per_generation` that fit in
// `budget` (a generation is never cut short).
int64_t WholeGenerations(int64_t total, int64_t per_generation, int64_t budget);

// "'kss' is not a parameter of model quarter_car (did you mean 'ks'? known: ...)".
std::string NotAParameterMessage(const std::string& name, const sim::CompiledModel& model);

// The model's parameter called `name`, or null.
const sim::ParameterInfo* FindParameter(const sim::CompiledModel& model, const std::string& name);

// The name a metric's values are stored under: its own, or "scenario/output/kind" (the
// scenario part only when it names one).
std::string MetricName(const sim::MetricSpec& metric);

// A fixed design (DOE, sweep) runs every point, so a budget below them is refused. Fills
// plan->make_algorithm and evaluations_total.
absl::Status FixedPlan(const v1::StudySpec& spec, const SpecLimits& limits,
                       std::vector<FixedPoint> points, const std::string& field,
                       StudyPlan* plan);

// MIGA's options from the spec's (field: "algorithm.miga." or the inner optimiser's), with
// the objectives' weights and the constraints' penalty weights and scales.
absl::StatusOr<MigaOptions> MigaFromSpec(const v1::MigaOptions& options, const std::string& field,
                                         const v1::StudySpec& spec, const StudyPlan& plan);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_SERVICE_PLAN_COMMON_H_
