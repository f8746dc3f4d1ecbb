#include "coordinator/dispatch/batch_size.h"

#include <algorithm>
#include <cmath>

namespace sprung::coordinator {

int AutoBatchSize(std::size_t candidates, int slots, double seconds_per_candidate) {
  double batch = kFirstBatchSize;
  if (std::isfinite(seconds_per_candidate) && seconds_per_candidate > 0.0) {
    batch = std::ceil(kTargetCallSeconds / seconds_per_candidate);
  }
  // Two calls per slot at least: ceil(candidates / (2 slots)).
  const double per_slot = std::ceil(static_cast<double>(candidates) /
                                    (2.0 * static_cast<double>(std::max(1, slots))));
  batch = std::min({batch, std::max(1.0, per_slot), static_cast<double>(kMaxAutoBatchSize)});
  return static_cast<int>(std::max(1.0, batch));
}

}  // namespace sprung::coordinator
