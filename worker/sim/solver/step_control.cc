#include "worker/sim/solver/step_control.h"

#include <algorithm>
#include <string>

#include "absl/strings/str_format.h"

namespace sprung::sim {

bool StepAllowed(const SolverOptions& options, std::string_view method, double t, double t_end,
                 double interval, double* h, bool* last, SimulationSummary* summary) {
  if (summary->steps + summary->rejected_steps >= options.max_steps) {
    summary->termination = SimulationSummary::Termination::kTooManySteps;
    summary->message = absl::StrFormat(
        "the run took more than %.0f steps and stopped at t = %.6g s (the smallest step was "
        "%.3g s)",
        options.max_steps, t, summary->smallest_step);
    return false;
  }
  *last = t + 1.01 * *h >= t_end;
  if (*last) *h = t_end - t;
  if (*h <= 1e-14 * std::max(t, interval)) {
    summary->termination = SimulationSummary::Termination::kDiverged;
    summary->failure_time = t;
    summary->message = absl::StrFormat(
        "simulation diverged at t = %.6g s: the %s step fell to %.3g s", t, method, *h);
    return false;
  }
  return true;
}

bool DivergedAt(const ModelRhs& rhs, const double* y, double t, const SolverOptions& options,
                SimulationSummary* summary) {
  std::string why;
  if (!rhs.Diverged(y, options.max_displacement, &why)) return false;
  summary->termination = SimulationSummary::Termination::kDiverged;
  summary->failure_time = t;
  summary->message = absl::StrFormat("simulation diverged at t = %.6g s: %s", t, why);
  return true;
}

}  // namespace sprung::sim
