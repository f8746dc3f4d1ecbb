// The runner's checkpoint: the algorithm's own state plus what the runner derived once and
// must not derive again differently after a restart (nominal objective values, the
// hypervolume reference). Encoded as length-prefixed binary so doubles round-trip exactly.
#ifndef SPRUNG_COORDINATOR_STUDY_CHECKPOINT_ENVELOPE_H_
#define SPRUNG_COORDINATOR_STUDY_CHECKPOINT_ENVELOPE_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace sprung::coordinator {

struct CheckpointEnvelope {
  std::string algorithm_state;
  std::vector<double> nominal;          // per objective; empty when none normalised
  std::vector<double> reference_point;  // empty until known
};

std::string EncodeCheckpoint(const CheckpointEnvelope& envelope);
// DATA_LOSS when the bytes are not an envelope written by EncodeCheckpoint.
absl::StatusOr<CheckpointEnvelope> DecodeCheckpoint(const std::string& bytes);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_STUDY_CHECKPOINT_ENVELOPE_H_
