// The multi-island genetic algorithm as Isight defines it: the population is split into
// islands that evolve separately and exchange their best individuals along a ring every few
// generations. Binary-coded like Isight's (a gene of bits per variable, bit-flip mutation at
// a per-bit rate), tournament selection, two-point crossover, elitism. Single-objective: the
// fitness is a weighted sum of the objectives, constraints handled by Isight's penalty or by
// Deb's feasibility rules.
//
// Each Ask returns one generation for every island (num_islands * subpopulation_size
// candidates). Single-threaded; see algorithm.h for the determinism contract.
//
//   MigaOptions options;            // Isight's defaults: 10 x 10 x 10 = 1,000 evaluations
//   options.generations = 50;
//   SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<Miga> miga, Miga::Create(problem, options));
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_MIGA_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_MIGA_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "coordinator/algorithms/algorithm.h"
#include "coordinator/algorithms/binary_coding.h"
#include "coordinator/algorithms/pareto.h"
#include "common/random.h"
#include "nlohmann/json.hpp"

namespace sprung::coordinator {

enum class ConstraintHandling {
  // Isight: fitness + penalty_base + penalty_multiplier * (sum_i v_i w_i / s_i)^exponent
  // whenever any violation is positive.
  kPenalty,
  // Deb (2000): feasible beats infeasible; infeasible ones compare by the weighted, scaled
  // violation sum; feasible ones by fitness. Needs no tuning.
  kFeasibility,
};

struct MigaOptions {
  // Isight's defaults unless stated. Evaluations = num_islands * subpopulation_size *
  // generations, the initial random population counting as the first generation.
  int num_islands = 10;
  int subpopulation_size = 10;  // >= 2
  int generations = 10;

  double crossover_rate = 1.0;  // fraction of pairs crossed
  double mutation_rate = 0.01;  // per bit
  double migration_rate = 0.5;  // fraction of an island sent on migration, rounded
  int migration_interval = 5;   // generations between migrations
  int elite_size = 1;           // best of each island carried into the next generation

  // Tournament size as a fraction of the sub-population (Isight's "relative tournament
  // size"), at least 2: 0.5 picks the best of 5 random members of 10.
  double relative_tournament_size = 0.5;

  // Bits per continuous variable: resolution (upper - lower) / (2^gene_size - 1). Integer and
  // level variables use just enough bits for their values. In [1, 52].
  int gene_size = 20;
  // Gray code the genes, so adjacent values differ by one bit; plain binary would put
  // Hamming cliffs at every power of two. Our choice (Isight does not document its coding).
  bool gray_code = true;

  // Fitness = sum_j objective_weights[j] * objective_j. Empty: 1 for every objective.
  std::vector<double> objective_weights;

  ConstraintHandling constraint_handling = ConstraintHandling::kPenalty;
  // Isight's penalty. The multiplier must dwarf objective differences for the penalty to
  // bite; 1000 and exponent 2 suit objectives of order one.
  double penalty_base = 0.0;
  double penalty_multiplier = 1000.0;
  double penalty_exponent = 2.0;
  // Per-constraint weights w_i and scales s_i (> 0). Empty: 1 for every constraint.
  std::vector<double> constraint_weights;
  std::vector<double> constraint_scales;

  uint64_t seed = 0;

  // OK, or INVALID_ARGUMENT naming the offending field.
  absl::Status Validate() const;
  // Validate plus the sizes of the per-objective and per-constraint vectors.
  absl::Status ValidateFor(const Problem& problem) const;

  nlohmann::json ToJson() const;
};

class Miga final : public Algorithm {
 public:
  // INVALID_ARGUMENT when the options or the problem are invalid.
  static absl::StatusOr<std::unique_ptr<Miga>> Create(const Problem& problem,
                                                      const MigaOptions& options);

  // Ask returns the outstanding batch again if it has not been told yet, and an empty batch
  // once Done().
  std::vector<CandidatePoint> Ask() override;
  absl::Status Tell(const std::vector<PointResult>& results) override;
  bool Done() const override;
  int Generation() const override { return generation_; }
  // The best point ever evaluated (empty until an evaluation succeeds).
  std::vector<FrontMember> Front() const override;
  std::string Checkpoint() const override;
  absl::Status Restore(const std::string& state) override;

  // Scalar fitness of an evaluated individual, lower is better: the weighted sum, plus the
  // penalty in kPenalty mode; +infinity for a failed evaluation.
  double Fitness(const Individual& ind) const;

  // The island `island`'s current members, best first (empty before the first Tell). Each
  // member's `island` is where it was bred, so immigrants are recognisable.
  // REQUIRES: 0 <= island < num_islands.
  std::vector<Individual> Population(int island) const;

 private:
  struct Member {
    Individual ind;
    Chromosome genes;
  };

  Miga(const Problem& problem, const MigaOptions& options);

  double WeightedViolation(const Individual& ind) const;
  bool Better(const Individual& a, const Individual& b) const;
  void SortBestFirst(std::vector<Member>& members) const;
  const Member& Tournament(const std::vector<Member>& island);
  void Breed(int island, std::vector<Chromosome>& children);
  void Migrate();

  const Problem problem_;
  const MigaOptions options_;
  const BinaryCoding coding_;
  Random rng_;
  int generation_ = 0;
  int64_t next_id_ = 0;
  std::vector<std::vector<Member>> islands_;  // each kept best first
  std::vector<CandidatePoint> pending_;
  std::vector<Chromosome> pending_genes_;  // parallel to pending_
  std::optional<Member> best_;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_MIGA_H_
