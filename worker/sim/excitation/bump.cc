// bump: the half-sine bump of the quarter-car rig DOE paper (docs/references.md, 003) as a
// road profile,
//   z(x) = h sin(pi (x - d) / l)  for d < x < d + l, else 0,  x = speed t - axle_offset,
// which is the paper's z_r = h sin(pi v (t - d/v) / l) on d/v < t < (d + l)/v for the front
// axle. Velocity is dz/dx * speed, analytic; it jumps at the bump's ends like the profile's
// slope does.
#include <cmath>
#include <numbers>

#include "common/status_macros.h"
#include "worker/sim/excitation/parameters.h"
#include "worker/sim/excitation/road_feature.h"
#include "worker/sim/excitation/shapes.h"

namespace sprung::sim::excitation_internal {
namespace {

class Bump final : public RoadFeature {
 public:
  using RoadFeature::RoadFeature;

  double Displacement(double t) const override {
    const double u = Along(t);
    return Inside(u) ? height_ * std::sin(std::numbers::pi * u / length_) : 0.0;
  }
  double Velocity(double t) const override {
    const double u = Along(t);
    if (!Inside(u)) return 0.0;
    const double k = std::numbers::pi / length_;
    return height_ * k * std::cos(k * u) * speed_;
  }
};

}  // namespace

TypeInfo BumpType() {
  return {"bump",
          "Half-sine bump z = h sin(pi (x - d) / l) for d < x < d + l (road profile; needs "
          "speed > 0; x = speed t - axle_offset)",
          {Param("height", "m", "bump height h (negative: a dip)", 0.05, -10.0, 10.0),
           Param("length", "m", "bump length l along the road", 0.5, 1e-6, kNoLimit),
           Param("distance", "m", "distance d from the front axle's start to the bump", 1.0, 0.0,
                 kNoLimit)}};
}

Result MakeBump(const ExcitationSpec& spec, const Context& context) {
  SPRUNG_ASSIGN_OR_RETURN(Parameters p, Parameters::Parse(spec.parameters, BumpType().parameters,
                                                          "bump", context.field));
  SPRUNG_RETURN_IF_ERROR(RequireRoadSpeed("bump", context));
  return std::make_unique<Bump>(p.Get("height"), p.Get("length"), p.Get("distance"), context);
}

}  // namespace sprung::sim::excitation_internal
