// step: a displacement of `height` from `time` on (plus the axle delay). The jump is not
// representable as a velocity, so Velocity is 0 everywhere: tyre dampers see no impulse.
#include "common/status_macros.h"
#include "worker/sim/excitation/parameters.h"
#include "worker/sim/excitation/shapes.h"

namespace sprung::sim::excitation_internal {
namespace {

class Step final : public Excitation {
 public:
  Step(double height, double start) : height_(height), start_(start) {}
  double Displacement(double t) const override { return t >= start_ ? height_ : 0.0; }
  double Velocity(double) const override { return 0.0; }

 private:
  const double height_;
  const double start_;  // s, including the axle delay
};

}  // namespace

TypeInfo StepType() {
  return {"step",
          "Step of `height` at `time` (temporal; delayed by axle_offset / speed when speed > 0)",
          {Param("height", "m", "step height (ref. 004: 50 mm)", 0.05, -10.0, 10.0),
           Param("time", "s", "time of the step at the front axle", 0.0, 0.0, kNoLimit)}};
}

Result MakeStep(const ExcitationSpec& spec, const Context& context) {
  SPRUNG_ASSIGN_OR_RETURN(Parameters p, Parameters::Parse(spec.parameters, StepType().parameters,
                                                          "step", context.field));
  return std::make_unique<Step>(p.Get("height"), p.Get("time") + context.Delay());
}

}  // namespace sprung::sim::excitation_internal
