// NSGA-II (Deb, Pratap, Agarwal and Meyarivan, IEEE TEC 6(2), 2002) as an ask/tell
// Algorithm: real-coded with SBX crossover and polynomial mutation, binary tournament on
// (rank, crowding distance), (mu + lambda) elitist survival by non-dominated sorting with
// Deb's constrained domination, and optional islands with ring migration.
//
// Each Ask returns one generation for every island (population_size * num_islands
// candidates; the first is the random initial population). Single-threaded; see
// algorithm.h for the determinism contract.
//
//   Nsga2Options options;
//   options.generations = 250;
//   options.seed = 7;
//   SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<Nsga2> nsga2, Nsga2::Create(problem, options));
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_NSGA2_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_NSGA2_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "coordinator/algorithms/algorithm.h"
#include "coordinator/algorithms/pareto.h"
#include "common/random.h"
#include "nlohmann/json.hpp"

namespace sprung::coordinator {

struct Nsga2Options {
  // Individuals per island. Deb 2002 and pagmo2's examples use 100 on ZDT; larger fronts
  // resolve the trade-off more finely at a proportional cost per generation. >= 4.
  int population_size = 100;

  // Generations to evaluate, counting the random initial population as the first, so a run
  // costs population_size * num_islands * generations evaluations. (pagmo2's `gen` counts
  // offspring generations only; its gen = 99 is our 100.) >= 1.
  int generations = 100;

  // Probability that a selected pair is crossed at all (pagmo2 default 0.95; Deb 2002 0.9).
  double crossover_probability = 0.95;

  // SBX distribution index: larger keeps children nearer their parents (pagmo2 default 10;
  // Deb 2002 used 20). 10 explores more, which pays on ZDT's 30 variables. >= 0.
  double crossover_eta = 10.0;

  // Per-variable mutation probability. Unset: 1 / number of variables (Deb 2002's choice, so
  // one variable per child is mutated on average whatever the dimension). pagmo2's default
  // is a fixed 0.01. In [0, 1].
  std::optional<double> mutation_probability;

  // Polynomial-mutation distribution index: larger gives smaller steps (Deb 2002: 20;
  // pagmo2 default 50). 20 measured better on ZDT1 and ZDT3 at 10,000 evaluations (ZDT2
  // slightly worse; docs/algorithms.md).
  double mutation_eta = 20.0;

  // Islands evolve independently and exchange `migrants` individuals every
  // `migration_interval` generations along a ring (island i sends its best to i + 1, which
  // drops its worst). One island is plain NSGA-II. >= 1 each; migrants < population_size.
  int num_islands = 1;
  int migration_interval = 1;
  int migrants = 1;

  uint64_t seed = 0;

  // OK, or INVALID_ARGUMENT naming the offending field.
  absl::Status Validate() const;

  nlohmann::json ToJson() const;
};

class Nsga2 final : public Algorithm {
 public:
  // INVALID_ARGUMENT when the options or the problem are invalid (see ValidateProblem).
  static absl::StatusOr<std::unique_ptr<Nsga2>> Create(const Problem& problem,
                                                       const Nsga2Options& options);

  // Ask returns the outstanding batch again if it has not been told yet (a retried or
  // restored runner re-asks safely), and an empty batch once Done().
  std::vector<CandidatePoint> Ask() override;
  absl::Status Tell(const std::vector<PointResult>& results) override;
  bool Done() const override;
  int Generation() const override { return generation_; }
  // The non-dominated feasible members of the current populations (all islands), by id.
  std::vector<FrontMember> Front() const override;
  std::string Checkpoint() const override;
  absl::Status Restore(const std::string& state) override;

  // The current population of `island` (empty before the first Tell).
  // REQUIRES: 0 <= island < num_islands.
  const std::vector<Individual>& Population(int island) const { return islands_[island]; }

 private:
  Nsga2(const Problem& problem, const Nsga2Options& options);

  int Tournament(int island);
  std::vector<CandidatePoint> Offspring();
  void Survive(int island, std::vector<Individual> offspring);
  void Migrate();
  void Rerank();

  const Problem problem_;
  const Nsga2Options options_;
  const double mutation_probability_;  // resolved default
  Random rng_;
  int generation_ = 0;
  int64_t next_id_ = 0;
  std::vector<std::vector<Individual>> islands_;
  std::vector<RankAndCrowding> ranks_;  // derived from islands_, never serialised
  std::vector<CandidatePoint> pending_;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_NSGA2_H_
