// What an identification study fits: measured records, how their columns map onto a model's
// input channels and outputs, the parameters to identify with bounds, the fit domain, the
// segment fitted and the segment held out, the candidate-effect library to draw on and the
// budgets. Plain value types; ValidateProblem checks one as a whole (docs/identification.md).
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_PROBLEM_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_PROBLEM_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "worker/sim/spec.h"

namespace sprung::coordinator::identification {

// One measured record on a uniform time base (columns already in model units).
struct Record {
  std::string name;
  std::vector<double> time;  // s, strictly increasing and uniform
  std::map<std::string, std::vector<double>> columns;
};

// A record column onto a model input channel (inputs) or output (outputs):
// model value = scale * column + offset.
struct ChannelMap {
  std::string column;
  std::string target;
  double scale = 1.0;
  double offset = 0.0;
  double weight = 1.0;  // outputs only: relative weight in the error
};

// A time window [t_start, t_end] s of a record (times from the record's first sample;
// t_end 0 = to the end).
struct Segment {
  std::string record;
  double t_start = 0.0;
  double t_end = 0.0;
};

// Reserved target of a FitParameter: a delay (s) of every simulated output against the
// measurement, the "time delay" effect. It is applied by the engine, not the model.
inline constexpr char kOutputDelayTarget[] = "output_delay";

// Reserved target: the time constant (s) of a first-order lag applied to the measured series of
// input channel EffectSites::lag_input before it drives the model, the "input_lag" effect (an
// MR damper's field follows its command voltage with a lag). Applied by the engine.
inline constexpr char kInputLagTarget[] = "input_lag";

// True for kOutputDelayTarget and kInputLagTarget: the engine applies them, not the model.
inline bool IsEngineTarget(const std::string& target) {
  return target == kOutputDelayTarget || target == kInputLagTarget;
}

// One identified parameter. Its value is written to every target (model parameters or
// "<element>.<role>"), which ties e.g. the four cab mount dampings to one value.
struct FitParameter {
  std::string name;
  std::vector<std::string> targets;  // empty: {name}
  double lower = 0.0;
  double upper = 0.0;
  double initial = 0.0;  // NaN: the middle of the bounds
};

enum class FitDomain { kTime, kFrequency };

// Where the candidate effects go and what the diagnosis looks at.
struct EffectSites {
  // Connections that receive each structural effect (several = one shared parameter set,
  // e.g. friction in all four cab mounts).
  std::vector<std::string> connections;
  // Connection whose force is scaled by a measured channel (component_test's "scaled");
  // empty: no input-dependent candidates.
  std::string scaled_connection;
  // Model output giving the first connection's deflection (restoring-force view and the
  // amplitude scales of the library); its rate is its numerical derivative.
  std::string deflection_output;
  // Model output giving that connection's force (the library's force scale); empty: 1 kN.
  std::string force_output;
  // Model output reporting the scaling channel (the library's command scale); empty: 1.
  std::string command_output;
  // Input channel the input_lag candidate filters (a mapped input's target, e.g. "command");
  // empty: no input_lag candidate.
  std::string lag_input;
  // Smoothing band of the friction candidates (m/s); 0: 2 % of the RMS velocity.
  double friction_velocity = 0.0;
  // Fit parameter holding the site connections' damping (series_compliance takes it over);
  // empty: no series_compliance candidate.
  std::string damping_parameter;
  // Effect names to try (EffectNames()); empty: all that the sites allow.
  std::vector<std::string> effects;
};

// The largest automatic RK4 step of a fit, s: five times the solver's general default, which
// moved a 40 s, 500 Hz fit's validation error by 0.8 % and cut its time 3.4-fold
// (docs/identification.md, "Simulation step").
inline constexpr double kAutoMaxStep = 5e-4;

// A fit's RK4 step floor as a fraction of its step bound: a candidate whose fastest mode would
// need steps shorter than a twentieth of its longest possible RK4 step (max_step, or the sample
// interval when that is shorter; a Maxwell branch with a 1 us time constant) fails at
// once as too stiff. Such a point crawled through 40 s of record in 2 s of CPU per evaluation
// (docs/identification.md, "Simulation step").
inline constexpr double kMinStepFraction = 1.0 / 20;

struct FitBudget {
  // Global search (MIGA) before the first refinement; generations 0 = none.
  int islands = 4;
  int island_size = 10;
  int generations = 6;
  int lm_iterations = 30;
  int screen_lm_iterations = 4;  // per candidate effect (every parameter free)
  // Each refitted candidate also starts from short global searches over its own parameters
  // (2 islands x 8 x this many generations; 0: the screened start only).
  int start_generations = 4;
  // Bound on the RK4 step of nonlinear models (linear ones step exactly), s; 0: a quarter of
  // the record's sample interval, at most kAutoMaxStep.
  double max_step = 0.0;
  // Candidates refitted with everything free: the best-ranked ones that explain at least
  // min_explained of the residual's sum of squares in screening, at most max_refits.
  int max_refits = 3;
  double min_explained = 0.01;
  int max_effects = 4;           // loop steps that may add an effect
  std::uint64_t seed = 1;
  int batch_size = 16;
};

struct Acceptance {
  // An effect must cut the validation error by at least this fraction and lower the BIC by
  // at least min_bic_drop (docs/identification.md).
  double min_validation_gain = 0.02;
  double min_bic_drop = 10.0;
  // ... and its strength parameter (EffectRole::strength) must differ from zero by more than
  // min_z standard errors.
  double min_z = 3.0;
  // A step that moves a parameter the problem declared by more than this fraction is flagged:
  // the new effect takes over what it carried, or imitates another missing effect.
  double max_base_move = 0.3;
  // The final validation error above this multiple of the noise floor means structure
  // remains (residual_structure.h).
  double structure_ratio = 1.5;
};

// A limit the identified model must keep on the records it is fitted to (a mount's travel
// limit): a worker metric of one output, e.g. max_abs of mount_travel <= 0.02 m, over every
// simulated record (metric.scenario is ignored). A violation adds the penalty residual
// weight * violation / |bound| (bound 0: the violation itself) to the least squares, and a
// candidate effect whose refit violates a limit more than the current fit does is refused.
struct OutputLimit {
  std::string name;        // empty: "<output> <kind>"
  sim::MetricSpec metric;
  bool at_least = false;   // false: metric <= bound; true: metric >= bound
  double bound = 0.0;
  double weight = 10.0;
};

struct IdentificationProblem {
  std::string name;
  sim::ModelSpec model;
  std::vector<Record> records;
  std::vector<ChannelMap> inputs;
  std::vector<ChannelMap> outputs;
  std::vector<FitParameter> parameters;
  Segment fit;
  Segment validation;
  FitDomain domain = FitDomain::kTime;
  double f_low = 0.0;   // frequency domain band (Hz); f_high 0 = Nyquist
  double f_high = 0.0;
  EffectSites sites;
  std::vector<OutputLimit> constraints;
  FitBudget budget;
  Acceptance acceptance;
};

// INVALID_ARGUMENT naming the field: unknown record, channel, output or parameter target,
// ragged or non-uniform records, non-finite samples, lower > upper, empty windows, ...
// Compiles the model (sim layer) to check targets and channels.
absl::Status ValidateProblem(const IdentificationProblem& problem);

// The limit's name in reports: its name, or "<output> <kind>".
std::string LimitName(const OutputLimit& limit);

// Loads CSV text into a Record keeping only `columns` (in model units after scale/offset are
// applied later). Tolerates quoted header names and one trailing comma per line (spreadsheet
// exports); everything else is as strict as sim::ParseChannelsCsv. resample_hz > 0 resamples
// with the boxcar anti-alias filter when going down.
absl::StatusOr<Record> ParseRecordCsv(const std::string& text, const std::string& name,
                                      const std::string& time_column,
                                      const std::vector<std::string>& columns,
                                      double resample_hz, const std::string& source);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_PROBLEM_H_
