// sprung.v1.IdentificationSpec -> IdentificationProblem: reads the CSV records (relative paths
// against `base_dir`), applies defaults for unset fields. INVALID_ARGUMENT naming the field
// ("records[0].csv: ...", "domain: ..."); NOT_FOUND for an unreadable file. The result still
// goes through ValidateProblem in Identify.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_SPEC_PROTO_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_SPEC_PROTO_H_

#include <string>

#include "absl/status/statusor.h"
#include "coordinator/identification/problem.h"
#include "sprung/v1/identification.pb.h"

namespace sprung::coordinator::identification {

absl::StatusOr<IdentificationProblem> ProblemFromSpec(const v1::IdentificationSpec& spec,
                                                      const std::string& base_dir);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_SPEC_PROTO_H_
