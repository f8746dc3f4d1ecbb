// A resume point (resume.h) as JSON, for the coordinator to store after every step and read
// back after a restart:
//
//   control.on_resume_point = [&](const ResumePoint& p) { Save(ResumeToJson(p).dump()); };
//   ...after a restart:
//   absl::StatusOr<ResumePoint> point = ResumeFromJson(nlohmann::json::parse(saved));
//   control.resume_from = &*point;
//   Identify(problem, evaluator, control);  // continues with the screening of point.current
//
// The steps are written as result_json.h writes them (without series); numbers round-trip
// exactly. Pure; thread-safe.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_IO_RESUME_JSON_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_IO_RESUME_JSON_H_

#include "absl/status/statusor.h"
#include "coordinator/identification/resume.h"
#include "nlohmann/json.hpp"

namespace sprung::coordinator::identification {

nlohmann::json ResumeToJson(const ResumePoint& point);

// INVALID_ARGUMENT naming the path ("current.parameters[1].targets: missing"), also when the
// stored parameters do not match their step's fitted values.
absl::StatusOr<ResumePoint> ResumeFromJson(const nlohmann::json& j);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_IO_RESUME_JSON_H_
