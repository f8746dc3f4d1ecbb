// sprung.v1.IdentificationSpec -> IdentificationProblem: reads the CSV records (relative paths
// against `base_dir`), applies defaults for unset fields. INVALID_ARGUMENT naming the field
// ("records[0].csv: ...", "domain: ..."); NOT_FOUND for an unreadable file. The result still
// goes through ValidateProblem in Identify.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_IO_SPEC_PROTO_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_IO_SPEC_PROTO_H_

#include <string>

#include "absl/status/statusor.h"
#include "coordinator/identification/problem.h"
#include "sprung/v1/identification.pb.h"

namespace sprung::coordinator::identification {

absl::StatusOr<IdentificationProblem> ProblemFromSpec(const v1::IdentificationSpec& spec,
                                                      const std::string& base_dir);

// `spec` with every record inline (time + columns, as the coordinator needs them: it reads no
// client files): CSV records are loaded as ProblemFromSpec loads them (resample_hz and t_max
// applied, only the mapped columns), inline ones are cut to t_max; csv, time_column,
// resample_hz and t_max come back cleared. Errors as ProblemFromSpec's for the records.
absl::StatusOr<v1::IdentificationSpec> InlineRecords(const v1::IdentificationSpec& spec,
                                                     const std::string& base_dir);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_IO_SPEC_PROTO_H_
