// How many candidates one worker call carries when a study leaves batch_size at 0 (auto).
// A call costs the service about 0.3 ms of fixed work (protobuf both ways, the round trip, the
// worker's hand-off; docs/performance.md), so a call should hold several milliseconds of
// simulation; and a generation should still give every in-flight slot of the pool at least two
// calls, so that no worker idles while another finishes a long batch.
#ifndef SPRUNG_COORDINATOR_DISPATCH_BATCH_SIZE_H_
#define SPRUNG_COORDINATOR_DISPATCH_BATCH_SIZE_H_

#include <cstddef>

namespace sprung::coordinator {

// Simulation a call should hold (s): the service's fixed cost is then below about 6 %.
inline constexpr double kTargetCallSeconds = 5e-3;
// Used before any candidate of the study has been timed (the former fixed default).
inline constexpr int kFirstBatchSize = 16;
inline constexpr int kMaxAutoBatchSize = 4096;

// The batch for `candidates` candidates over `slots` in-flight slots (>= 1), given the
// study's measured simulation time per candidate (s; <= 0 or non-finite: not measured yet).
// In [1, kMaxAutoBatchSize]; pure.
int AutoBatchSize(std::size_t candidates, int slots, double seconds_per_candidate);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_DISPATCH_BATCH_SIZE_H_
