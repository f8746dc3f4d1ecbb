// Turns a StudySpec (the wire type) into a StudyPlan (plain types for the runner), validating
// the whole spec first: every mistake is INVALID_ARGUMENT naming the field, e.g.
// "variables[2].lower: 5 is greater than upper 3". Nothing is stored before this passes.
// Building checks every field without simulating; CheckNominalDesign is the one check that
// simulates, kept apart so that resuming a stored study does not pay for it. What every kind
// shares is checked here, each kind's own part by its builder (plan_kinds.h).
// Pure functions; thread-safe.
#ifndef SPRUNG_COORDINATOR_SERVICE_PLAN_BUILDER_H_
#define SPRUNG_COORDINATOR_SERVICE_PLAN_BUILDER_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "coordinator/study/study_plan.h"
#include "sprung/v1/studies.pb.h"

namespace sprung::coordinator {

// Documented ceilings on what one study may ask for.
struct SpecLimits {
  int64_t max_evaluations = 10'000'000;
  int max_variables = 1000;
  int max_objectives = 16;
  int max_constraints = 64;
  int max_population = 100'000;
  int max_batch_size = 4096;
  size_t max_name_length = 200;
};

absl::StatusOr<std::unique_ptr<StudyPlan>> BuildStudyPlan(const v1::StudySpec& spec,
                                                          const std::string& study_id,
                                                          const SpecLimits& limits = {});

// Simulates the plan's nominal design once: a refused fixed value (a negative mass in
// model.parameters, a duration over the limits) is INVALID_ARGUMENT "model: ..." here, not a
// failure of every evaluation later. For a new study; a stored study's spec passed it when
// it was created, so resuming skips it.
absl::Status CheckNominalDesign(const StudyPlan& plan);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_SERVICE_PLAN_BUILDER_H_
