// Evaluation entry point of the sim library: validate a request once, then evaluate any
// number of candidates against it.
//
//   // Fails with INVALID_ARGUMENT naming the field.
//   SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<PreparedRequest> prepared, Prepare(input));
//   CandidateResult r = prepared->Evaluate(candidate);
//
// A PreparedRequest is immutable after Prepare and may be used from several threads at once
// (Evaluate is const and allocates its own working state). Work that does not depend on the
// candidate (road synthesis, series resampling) is done once in Prepare.
#ifndef SPRUNG_WORKER_SIM_EVALUATE_H_
#define SPRUNG_WORKER_SIM_EVALUATE_H_

#include <functional>
#include <memory>

#include "absl/status/statusor.h"
#include "worker/sim/solver/solver.h"
#include "worker/sim/spec.h"

namespace sprung::sim {

// Documented limits on what one candidate may ask for; beyond them a candidate is INVALID.
struct Limits {
  double max_duration = 3600.0;        // s of simulated time per scenario
  double max_sample_rate = 100000.0;   // Hz
  double max_samples = 2.0e7;          // duration * sample_rate per scenario
};

// Told how many scenarios of the candidate being evaluated are done (progress).
using ScenarioObserver = std::function<void(int scenarios_done)>;

class PreparedRequest {
 public:
  virtual ~PreparedRequest() = default;
  // Evaluates one candidate. Never aborts on bad values: a refused value is kInvalid with a
  // message naming the parameter; divergence or non-finite state is kFailed with the reason.
  virtual CandidateResult Evaluate(const Candidate& candidate) const = 0;
  // The same, telling `on_scenario` after each simulated scenario; by default it is not told.
  virtual CandidateResult Evaluate(const Candidate& candidate,
                                   const ScenarioObserver& on_scenario) const {
    (void)on_scenario;
    return Evaluate(candidate);
  }
};

// Checks the request as a whole: unknown topology, connection, element type, element role,
// excitation type, scenario, output or metric kind, duplicate names, malformed series. Errors
// are INVALID_ARGUMENT with the field path, e.g. "scenarios[1].excitation.type: unknown
// excitation type 'bumpp' (did you mean 'bump'? known: step, bump, ...)": an unknown name gets
// the nearest known one and the known names (common/text/suggest.h). Fixed parameter values
// are checked per candidate (they may be overridden), so an out-of-range fixed value fails
// every candidate, not the request.
// `solver` chooses the integration method and its steps (worker/sim/solver/solver.h); the
// defaults are what the service uses.
absl::StatusOr<std::unique_ptr<PreparedRequest>> Prepare(const EvaluateInput& input,
                                                         const Limits& limits = {},
                                                         const SolverOptions& solver = {});

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_EVALUATE_H_
