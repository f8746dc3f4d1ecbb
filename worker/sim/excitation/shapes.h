// Internal to worker/sim/excitation: one factory and one catalogue entry per excitation type,
// dispatched by excitation.cc. Each factory validates its own parameters.
#ifndef SPRUNG_WORKER_SIM_EXCITATION_SHAPES_H_
#define SPRUNG_WORKER_SIM_EXCITATION_SHAPES_H_

#include <limits>
#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "worker/sim/catalogue.h"
#include "worker/sim/excitation/excitation.h"
#include "worker/sim/spec.h"

namespace sprung::sim::excitation_internal {

// Upper bound of a range with no practical limit.
inline constexpr double kNoLimit = std::numeric_limits<double>::max();

// What every factory needs besides the spec; validated by MakeExcitation.
struct Context {
  double speed = 0.0;        // m/s, >= 0
  double duration = 0.0;     // s, >= 0
  double axle_offset = 0.0;  // m behind the front axle
  std::string field;         // error prefix, e.g. "scenarios[0].excitation"
  // Time for the channel to reach a point the front axle reaches at t: offset / speed, or 0
  // when standing still (temporal shapes then act on every channel at once).
  double Delay() const { return speed > 0.0 ? axle_offset / speed : 0.0; }
};

using Result = absl::StatusOr<std::unique_ptr<Excitation>>;

TypeInfo StepType();
Result MakeStep(const ExcitationSpec& spec, const Context& context);

TypeInfo BumpType();
Result MakeBump(const ExcitationSpec& spec, const Context& context);

TypeInfo SineType();
Result MakeSine(const ExcitationSpec& spec, const Context& context);

TypeInfo Iso8608Type();
Result MakeIso8608(const ExcitationSpec& spec, const Context& context);

TypeInfo SeriesType();
Result MakeSeries(const ExcitationSpec& spec, const Context& context);

TypeInfo CleatType();
Result MakeCleat(const ExcitationSpec& spec, const Context& context);

TypeInfo WhiteNoiseType();
Result MakeWhiteNoise(const ExcitationSpec& spec, const Context& context);

}  // namespace sprung::sim::excitation_internal

#endif  // SPRUNG_WORKER_SIM_EXCITATION_SHAPES_H_
