// Gaussian-process Bayesian optimisation (Jones, Schonlau and Welch 1998, "Efficient global
// optimization of expensive black-box functions") as an ask/tell Algorithm, for models too
// expensive for a population method: it spends a few hundred evaluations where NSGA-II spends
// tens of thousands, and pays for it in modelling: on Hartmann-6 with the default options an
// Ask took 10-50 ms up to 60 points and 0.2 s (2 s when re-fitting) at the 500-point cap.
//
// Each output (objective and constraint violation) gets an independent Gaussian process with a
// Matern 5/2 ARD kernel (Rasmussen and Williams 2006) over the variables mapped to the unit
// box, its targets standardised; hyperparameters by maximum marginal likelihood
// (hyperparameter_fit.h gives the bounds and the noise floor). The first Ask is a Latin
// hypercube; every later one proposes `batch_size` points that maximise
//   1 objective:   log EI (Ament et al. 2023) of the best feasible value so far;
//   2 objectives:  log of the exact EHVI (box decomposition; Emmerich et al. 2006, Yang et al.
//                  2019) of the feasible non-dominated set;
//   3 objectives:  log of a Monte Carlo EHVI over mc_samples standard-normal draws fixed for
//                  the Ask (common random numbers, so the local refinement sees a smooth
//                  function); exact 3-D box decompositions exist but are not worth their
//                  code at these budgets;
// plus, for every constraint, log P(violation <= 0) (the violation GP's Gaussian); until some
// point is feasible, only the sum of those. The EHVI reference point is the worst feasible
// value observed in each objective plus 10 % of its observed range. Batches are built by the
// Kriging believer (Ginsbourger, Le Riche and Carraro 2010): each chosen point is added to every
// GP at its posterior mean (same hyperparameters) before the next is chosen, and joins the
// incumbent or front if its predicted violations are all <= 0. Acquisitions are maximised by
// acquisition_search.h; integer and level variables are snapped before scoring. Every point
// the model chose carries its Prediction: each objective GP's posterior mean and sd there,
// from the fitted model (before any believer point), so it can be set beside the result.
//
// Decisions:
//   - A failed evaluation (ok == false, or a non-finite output) enters every GP at the worst
//     value observed for that output among successful points, so the model learns that the
//     region is bad without inventing a scale; it is never the incumbent or on the front. If no
//     evaluation has succeeded yet, Ask proposes uniformly random points.
//   - Cost cap: with more than max_gp_points observations, the GPs are fitted to the best
//     max_gp_points / 2 (by constrained non-dominated rank, then order told) plus a uniformly
//     random (seeded) sample of the rest, so one Ask costs at most O(max_gp_points^3) per
//     likelihood evaluation. Hyperparameters are re-optimised at every Ask while the GP holds
//     at most 200 points; beyond that, every refit_interval-th Ask and from the previous
//     optimum only (the others reuse it).
//   - Violations arrive clamped at 0, so a violation GP sees every feasible point as 0 and
//     gives P(feasible) of about 1/2 next to them: a common factor over the observed feasible
//     region, so it does not distort the ranking there; it does favour unexplored regions the
//     model thinks comfortably feasible, which is the exploration wanted.
//   - A proposal identical to a known or already chosen point (possible only with integer or
//     level variables) is replaced by a uniformly random point.
//   - Multi-start: hyper_starts random starts (hyperparameter_fit.h's RandomTheta) plus the
//     previous optimum (DefaultTheta before the first fit), hyper_max_evaluations each.
//
// Single-threaded; see algorithm.h for the determinism contract. Results are matched to the
// outstanding batch by id, so the told order does not matter. Front() reports this study's own
// evaluations: the best feasible point (1 objective) or the feasible non-dominated set.
//
//   BayesianOptions options;
//   options.max_evaluations = 150;
//   options.batch_size = 4;               // one per free worker
//   SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<BayesianOptimizer> bo,
//                           BayesianOptimizer::Create(problem, options));
//   SPRUNG_RETURN_IF_ERROR(bo->Seed(earlier_study_points));   // optional warm start
//   while (!bo->Done()) { ... Ask, evaluate, Tell as in algorithm.h ... }
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_BAYESIAN_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_BAYESIAN_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/random.h"
#include "coordinator/algorithms/algorithm.h"
#include "coordinator/algorithms/pareto.h"
#include "nlohmann/json.hpp"

namespace sprung::coordinator {

struct BayesianOptions {
  // Evaluations told before Done() (Seed points not counted). >= 1.
  int max_evaluations = 100;

  // Points per model-based Ask; the integrator sizes it to the free workers. Larger batches
  // use workers better but each believer point is a guess, so returns per evaluation fall.
  // >= 1.
  int batch_size = 1;

  // Size of the initial Latin hypercube (the first Ask), less the successful Seed points.
  // Unset: max(2 d + 1, batch_size) for d variables, enough to fit d length scales roughly
  // and to fill the first batch. Capped at max_evaluations. >= 1 when set.
  std::optional<int> initial_points;

  // Observations the GPs are fitted to at most (see the cost cap above). >= 10.
  int max_gp_points = 500;

  // Beyond 200 GP points, hyperparameters are re-optimised every refit_interval Asks. >= 1.
  int refit_interval = 5;

  // Random starts of the likelihood maximisation besides the previous optimum (>= 0), and
  // L-BFGS evaluations per start (>= 1). Fewer are faster and fit small data sets worse.
  int hyper_starts = 4;
  int hyper_max_evaluations = 100;

  // Acquisition maximisation (acquisition_search.h): uniform screen points (>= 1), points
  // refined by BOBYQA (>= 0) and acquisition evaluations per refinement (>= 1).
  int num_candidates = 2000;
  int refine_starts = 4;
  int refine_max_evaluations = 100;

  // Standard-normal draws per Monte Carlo EHVI estimate (3 objectives): error about
  // 1 / sqrt(mc_samples) of the improvement's spread. >= 1.
  int mc_samples = 128;

  // Designs to evaluate first (x in the problem's variable order, within its bounds), for
  // example the current design and its known variants. They open the first Ask, in the order
  // given, and count as part of the initial design and of max_evaluations; the Latin
  // hypercube fills what is left of initial_points.
  std::vector<std::vector<double>> enqueue;

  uint64_t seed = 0;

  // OK, or INVALID_ARGUMENT "BayesianOptions.FIELD: ..." naming the offending field.
  absl::Status Validate() const;

  nlohmann::json ToJson() const;
};

class BayesianOptimizer final : public Algorithm {
 public:
  // INVALID_ARGUMENT when the options or the problem are invalid (ValidateProblem), the
  // problem has more than 3 objectives, or an enqueued design does not fit the problem
  // ("BayesianOptions.enqueue[1]: ...").
  static absl::StatusOr<std::unique_ptr<BayesianOptimizer>> Create(const Problem& problem,
                                                                   const BayesianOptions& options);

  // Warm start: adds points evaluated elsewhere (an earlier study of the same problem) to the
  // model, in the order given, before the first Ask. They shrink the initial design (by the
  // number that succeeded), inform every GP and the incumbent, are kept in checkpoints, and do
  // not count towards max_evaluations nor appear in Front() (their ids belong to another
  // study). Failed results are accepted and treated like this study's failures.
  // FAILED_PRECONDITION after the first Ask; INVALID_ARGUMENT (naming the entry) when an x has
  // the wrong size or a non-finite value, or a successful result has the wrong number of
  // objectives or violations or a negative violation. Nothing is added on error.
  absl::Status Seed(
      const std::vector<std::pair<std::vector<double>, PointResult>>& prior) override;

  // Ask returns the outstanding batch again if it has not been told yet, and an empty batch
  // once Done(). The first Ask is the initial design, later ones batch_size points (fewer at
  // the end of the budget).
  std::vector<CandidatePoint> Ask() override;
  absl::Status Tell(const std::vector<PointResult>& results) override;
  bool Done() const override;
  int Generation() const override { return generation_; }
  std::vector<FrontMember> Front() const override;
  std::string Checkpoint() const override;
  absl::Status Restore(const std::string& state) override;

  // This study's evaluations in id order (failed ones included, ok == false).
  const std::vector<Individual>& Observations() const { return observations_; }

  // The hyperparameters of each output's GP (objectives, then constraints) from the last fit,
  // as kernel.h's theta; empty before the first model-based Ask.
  const std::vector<Eigen::VectorXd>& Hyperparameters() const { return thetas_; }

 private:
  BayesianOptimizer(const Problem& problem, const BayesianOptions& options);

  std::vector<CandidatePoint> InitialDesign(int count);
  std::vector<CandidatePoint> ModelBatch(int count);
  std::vector<CandidatePoint> RandomBatch(int count);
  std::vector<int> GpSubset(const std::vector<const Individual*>& data);

  const Problem problem_;
  const BayesianOptions options_;
  const int initial_points_;  // resolved default, before subtracting Seed points
  Random rng_;
  int generation_ = 0;
  int64_t next_id_ = 0;
  int asks_since_fit_ = 0;
  std::vector<Eigen::VectorXd> thetas_;
  std::vector<Individual> prior_;
  std::vector<Individual> observations_;
  std::vector<CandidatePoint> pending_;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_BAYESIAN_BAYESIAN_H_
