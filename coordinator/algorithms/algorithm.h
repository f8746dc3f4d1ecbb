// Ask/tell optimisers and analyses. An Algorithm proposes a whole generation of candidates,
// is told their results (in any order), and repeats until Done(). It is single-threaded
// (callers serialise access), seeded and deterministic: the same options and seed produce the
// same candidates and the same front whatever order results are told in.
//
//   std::unique_ptr<Algorithm> a = ...;
//   while (!a->Done()) {
//     std::vector<CandidatePoint> batch = a->Ask();
//     std::vector<PointResult> results = Evaluate(batch);   // any order, any split
//     SPRUNG_RETURN_IF_ERROR(a->Tell(results));
//     store(a->Checkpoint());
//   }
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_ALGORITHM_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_ALGORITHM_H_

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"

namespace sprung::coordinator {

// One design variable. Continuous in [lower, upper]; integer rounds to whole numbers;
// non-empty `levels` restricts it to those values (lower/upper then span the levels).
struct Variable {
  std::string name;
  double lower = 0.0;
  double upper = 1.0;
  bool integer = false;
  std::vector<double> levels;
};

// What the algorithm optimises: every objective is minimised (the study layer negates
// maximised ones and applies normalisation), constraints arrive as violations >= 0
// (0 = satisfied).
struct Problem {
  std::vector<Variable> variables;
  int num_objectives = 1;
  int num_constraints = 0;
};

// A surrogate model's forecast of a candidate's objectives, made when it was proposed, in the
// algorithm's (minimised) space: what the dashboard sets beside the evaluation's result.
struct Prediction {
  std::vector<double> mean;  // per objective
  std::vector<double> sd;    // per objective, >= 0 (the latent function's, noise excluded)
};

struct CandidatePoint {
  int64_t id = 0;          // unique within the study, assigned in order of creation
  int generation = 0;
  int island = 0;
  std::vector<double> x;   // one value per variable, inside its bounds and on its levels
  // Set only by model-based algorithms (bayesian), for points their model chose.
  std::optional<Prediction> prediction = std::nullopt;
};

struct PointResult {
  int64_t id = 0;
  bool ok = true;                      // false: evaluation failed; ranked behind every success
  std::vector<double> objectives;      // num_objectives values when ok
  std::vector<double> violations;      // num_constraints values >= 0 when ok
};

// A member of the current front (NSGA-II: the non-dominated feasible set; single-objective
// algorithms: the best point found).
struct FrontMember {
  int64_t id = 0;
  std::vector<double> x;
  std::vector<double> objectives;
  std::vector<double> violations;
};

class Algorithm {
 public:
  virtual ~Algorithm() = default;

  // The next generation's candidates. REQUIRES: !Done() and the previous Ask was fully told.
  virtual std::vector<CandidatePoint> Ask() = 0;

  // Results of every candidate of the last Ask, in any order. INVALID_ARGUMENT when an id is
  // unknown, missing or repeated, or a vector has the wrong size.
  virtual absl::Status Tell(const std::vector<PointResult>& results) = 0;

  virtual bool Done() const = 0;

  // Generations completed (Tell calls accepted).
  virtual int Generation() const = 0;

  // The current front; for single-objective algorithms the best point (empty before any
  // successful evaluation).
  virtual std::vector<FrontMember> Front() const = 0;

  // Complete state (population, PRNG, counters) as bytes; Restore on a fresh instance built
  // with the same options continues exactly as this one would.
  virtual std::string Checkpoint() const = 0;
  virtual absl::Status Restore(const std::string& state) = 0;

  // Warm start: points evaluated elsewhere (an earlier study of the same variables; x in this
  // problem's variable order, results as Tell takes them), given before the first Ask.
  // UNIMPLEMENTED for an algorithm that cannot use them (the default); an implementation says
  // what it does with them.
  virtual absl::Status Seed(
      const std::vector<std::pair<std::vector<double>, PointResult>>& /*prior*/) {
    return absl::UnimplementedError("this algorithm takes no warm start");
  }
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_ALGORITHM_H_
