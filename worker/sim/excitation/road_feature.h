// Internal to worker/sim/excitation: what the road profiles share. A feature (bump, cleat) of
// height h and length l starts a distance d along the road; the channel at axle_offset behind
// the front axle is at x = speed t - axle_offset.
#ifndef SPRUNG_WORKER_SIM_EXCITATION_ROAD_FEATURE_H_
#define SPRUNG_WORKER_SIM_EXCITATION_ROAD_FEATURE_H_

#include <string>

#include "absl/status/status.h"
#include "worker/sim/excitation/excitation.h"
#include "worker/sim/excitation/shapes.h"

namespace sprung::sim::excitation_internal {

// OK when the scenario moves; otherwise the error at context.field saying that `type` is a road
// profile and needs a positive scenario speed.
absl::Status RequireRoadSpeed(const std::string& type, const Context& context);

class RoadFeature : public Excitation {
 public:
  // REQUIRES: context.speed > 0 (RequireRoadSpeed), length > 0.
  RoadFeature(double height, double length, double distance, const Context& context)
      : height_(height),
        length_(length),
        distance_(distance),
        speed_(context.speed),
        axle_offset_(context.axle_offset) {}

 protected:
  // Distance past the feature's start at time t, m.
  double Along(double t) const { return speed_ * t - axle_offset_ - distance_; }
  bool Inside(double u) const { return u > 0.0 && u < length_; }

  const double height_, length_, distance_, speed_, axle_offset_;
};

}  // namespace sprung::sim::excitation_internal

#endif  // SPRUNG_WORKER_SIM_EXCITATION_ROAD_FEATURE_H_
