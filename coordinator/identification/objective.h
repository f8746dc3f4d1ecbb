// The objective every fit of the identification engine evaluates (identify.h): points of a
// subspace of a model's parameters, run through an Evaluator in batches, each batch reported
// to the run's observer (RunControl::on_evaluated) with the step and phase it belongs to. For
// this folder's engine only; thread-compatible.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_OBJECTIVE_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_OBJECTIVE_H_

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/status_macros.h"
#include "coordinator/dispatch/evaluator.h"
#include "coordinator/identification/identify.h"
#include "coordinator/identification/levenberg_marquardt.h"
#include "coordinator/identification/simulation.h"

namespace sprung::coordinator::identification {

// Evaluates points of a subspace: `free` indices vary, the rest stay at `base`. Every batch
// is reported to the run's observer with the step and phase it belongs to.
class Objective {
 public:
  Objective(const Simulation& sim, Evaluator& evaluator, const IdentificationProblem& problem,
            const RunControl& control, std::vector<int> free, Eigen::VectorXd base, int step,
            std::string phase)
      : sim_(sim),
        evaluator_(evaluator),
        on_evaluated_(control.on_evaluated),
        free_(std::move(free)),
        base_(std::move(base)),
        step_(step),
        phase_(std::move(phase)) {
    control_.batch_size = problem.budget.batch_size;
    control_.cancelled = control.cancelled;
    control_.on_waiting = control.on_waiting;
  }

  void set_phase(std::string phase) { phase_ = std::move(phase); }

  Eigen::VectorXd Full(const Eigen::VectorXd& sub) const {
    Eigen::VectorXd x = base_;
    for (std::size_t i = 0; i < free_.size(); ++i) x[free_[i]] = sub[static_cast<int>(i)];
    return x;
  }
  Eigen::VectorXd Sub(const Eigen::VectorXd& full) const {
    Eigen::VectorXd s(free_.size());
    for (std::size_t i = 0; i < free_.size(); ++i) s[static_cast<int>(i)] = full[free_[i]];
    return s;
  }
  Eigen::VectorXd Bound(bool upper) const {
    Eigen::VectorXd b(free_.size());
    for (std::size_t i = 0; i < free_.size(); ++i) {
      const FitParameter& p = sim_.model().parameters[free_[i]];
      b[static_cast<int>(i)] = upper ? p.upper : p.lower;
    }
    return b;
  }
  std::vector<std::string> Names() const {
    std::vector<std::string> n;
    for (int i : free_) n.push_back(sim_.model().parameters[i].name);
    return n;
  }

  BatchResiduals Residuals() {
    return [this](const std::vector<Eigen::VectorXd>& subs)
               -> absl::StatusOr<std::vector<std::optional<Eigen::VectorXd>>> {
      std::vector<Eigen::VectorXd> full;
      for (const Eigen::VectorXd& s : subs) full.push_back(Full(s));
      SPRUNG_ASSIGN_OR_RETURN(std::vector<PointResponse> rs, Run(full, false));
      std::vector<std::optional<Eigen::VectorXd>> out;
      for (PointResponse& r : rs) {
        if (r.ok) {
          out.emplace_back(std::move(r.residual));
        } else {
          out.emplace_back(std::nullopt);
        }
      }
      return out;
    };
  }

  // Full response (with series) of one full point.
  absl::StatusOr<PointResponse> Response(const Eigen::VectorXd& full) {
    SPRUNG_ASSIGN_OR_RETURN(std::vector<PointResponse> rs, Run({full}, true));
    return std::move(rs[0]);
  }

  int evaluations() const { return evaluations_; }

 private:
  absl::StatusOr<std::vector<PointResponse>> Run(const std::vector<Eigen::VectorXd>& full,
                                                 bool keep_series) {
    SPRUNG_ASSIGN_OR_RETURN(std::vector<PointResponse> rs,
                            sim_.Run(full, evaluator_, control_, keep_series));
    evaluations_ += static_cast<int>(full.size());
    if (on_evaluated_) {
      EvaluatedBatch batch;
      batch.step = step_;
      batch.phase = phase_;
      batch.parameters = &sim_.model().parameters;
      batch.points = &full;
      batch.responses = &rs;
      SPRUNG_RETURN_IF_ERROR(on_evaluated_(batch));
    }
    return rs;
  }

  const Simulation& sim_;
  Evaluator& evaluator_;
  const std::function<absl::Status(const EvaluatedBatch&)>& on_evaluated_;
  EvaluateControl control_;
  std::vector<int> free_;
  Eigen::VectorXd base_;
  int step_ = 0;
  std::string phase_;
  int evaluations_ = 0;
};

// begin, begin + 1, ..., end - 1.
std::vector<int> Range(int begin, int end);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_OBJECTIVE_H_
