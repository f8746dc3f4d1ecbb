// The candidate-effect library: each effect a physical term the models already compose (force
// elements added to the problem's site connections, or the engine's output delay), with its own
// parameters, bounds and starting values scaled from the measured motion. ApplyEffect adds one
// to a model under identification. Pure functions; thread-safe.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_EFFECTS_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_EFFECTS_H_

#include <map>
#include <string>
#include <vector>

#include "coordinator/identification/problem.h"
#include "worker/sim/spec.h"

namespace sprung::coordinator::identification {

// One free role of an effect's element: identified as "<effect>.<role>".
struct EffectRole {
  std::string role;
  double lower = 0.0;
  double upper = 0.0;
  double initial = 0.0;
  // Zero removes the effect (a friction force, a stiffness): the acceptance test asks this
  // role to differ from zero by more than Acceptance::min_z standard errors.
  bool strength = false;
};

struct Effect {
  std::string name;         // e.g. "coulomb_friction"
  std::string description;  // what physics it stands for
  // The element type; for an engine effect (delay) its reserved target instead
  // (kOutputDelayTarget, kInputLagTarget).
  std::string element_type;
  bool scaled = false;      // goes into the scaled connection (input-dependent term)
  bool delay = false;       // applied by the engine (output delay, input lag), not an element
  // series_compliance: the damper parameter it takes over (its old targets are fixed at 0).
  bool takes_over_damping = false;
  std::map<std::string, double> fixed;  // roles held at these values
  std::vector<EffectRole> free;
};

// Motion scales the library sizes bounds from (from the current fit's simulation).
struct MotionScales {
  double deflection_rms = 1e-2;  // m
  double deflection_max = 3e-2;  // m, largest |deflection|
  double compression_max = 3e-2; // m, largest -deflection (how far the site compresses)
  double extension_max = 3e-2;   // m, largest +deflection
  double velocity_rms = 0.1;     // m/s
  double force_rms = 1000.0;     // N (the site connection's simulated force)
  double command_rms = 1.0;      // the scaling channel
  double sample_interval = 1e-3; // s
  double friction_velocity = 0.0;  // m/s smoothing band; 0: 2 % of velocity_rms
};

// Every effect name, in library order.
std::vector<std::string> EffectNames();

// The effects `sites` allows (structural ones need connections, input-dependent ones a scaled
// connection), restricted to sites.effects when given; `damping_parameter` empty drops
// series_compliance.
std::vector<Effect> BuildLibrary(const EffectSites& sites, const MotionScales& scales,
                                 const std::string& damping_parameter);

// Adds `effect` to the model under identification: elements "<effect>_<connection>" in each
// site connection (or the scaled one), fit parameters "<effect>.<role>" tied across them,
// appended to *parameters with their initial values in *values. series_compliance fixes
// the damping parameter's model targets at 0 and moves that parameter onto the new elements.
void ApplyEffect(const Effect& effect, const EffectSites& sites,
                 const std::string& damping_parameter, sim::ModelSpec* model,
                 std::vector<FitParameter>* parameters, std::vector<double>* values);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_EFFECTS_H_
