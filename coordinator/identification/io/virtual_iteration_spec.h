// sprung.v1.VirtualIterationSpec -> VirtualIterationProblem: reads the record (CSV relative to
// `base_dir`, or inline), maps its columns onto model outputs (scale/offset), takes the sample
// rate from its uniform time base and applies the documented defaults for unset options
// (docs/identification.md, "Virtual iteration"). INVALID_ARGUMENT naming the field
// ("inputs[0]: ...", "record.time[12]: ..."); NOT_FOUND naming record.csv for an unreadable file.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_IO_VIRTUAL_ITERATION_SPEC_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_IO_VIRTUAL_ITERATION_SPEC_H_

#include <string>

#include "absl/status/statusor.h"
#include "coordinator/identification/virtual_iteration.h"
#include "sprung/v1/identification.pb.h"

namespace sprung::coordinator::identification {

struct VirtualIterationSetup {
  std::string name;
  VirtualIterationProblem problem;
  double t_start = 0.0;  // s, the record's first time (reconstructed inputs keep its time base)
};

absl::StatusOr<VirtualIterationSetup> VirtualIterationFromSpec(const v1::VirtualIterationSpec& spec,
                                                               const std::string& base_dir);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_IO_VIRTUAL_ITERATION_SPEC_H_
