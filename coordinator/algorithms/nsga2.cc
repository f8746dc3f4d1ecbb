#include "coordinator/algorithms/nsga2.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "absl/strings/str_cat.h"
#include "common/field_error.h"
#include "common/status_macros.h"
#include "coordinator/algorithms/batch.h"
#include "coordinator/algorithms/real_operators.h"
#include "coordinator/algorithms/state_codec.h"
#include "coordinator/algorithms/variables.h"

namespace sprung::coordinator {
namespace {

using nlohmann::json;

constexpr char kFormat[] = "sprung.nsga2.v1";

// Indices of `pop` from best to worst under the crowded comparison (rank ascending, then
// crowding descending), ties by index so the order is unique.
std::vector<int> CrowdedOrder(const RankAndCrowding& rc) {
  std::vector<int> order(rc.rank.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (rc.rank[a] != rc.rank[b]) return rc.rank[a] < rc.rank[b];
    if (rc.crowding[a] != rc.crowding[b]) return rc.crowding[a] > rc.crowding[b];
    return a < b;
  });
  return order;
}

}  // namespace

absl::Status Nsga2Options::Validate() const {
  if (population_size < 4) return FieldError("Nsga2Options.population_size", "must be >= 4");
  if (generations < 1) return FieldError("Nsga2Options.generations", "must be >= 1");
  if (!(crossover_probability >= 0.0 && crossover_probability <= 1.0)) {
    return FieldError("Nsga2Options.crossover_probability", "must be in [0, 1]");
  }
  if (!(crossover_eta >= 0.0) || !std::isfinite(crossover_eta)) {
    return FieldError("Nsga2Options.crossover_eta", "must be finite and >= 0");
  }
  if (mutation_probability.has_value() &&
      !(*mutation_probability >= 0.0 && *mutation_probability <= 1.0)) {
    return FieldError("Nsga2Options.mutation_probability", "must be in [0, 1]");
  }
  if (!(mutation_eta >= 0.0) || !std::isfinite(mutation_eta)) {
    return FieldError("Nsga2Options.mutation_eta", "must be finite and >= 0");
  }
  if (num_islands < 1) return FieldError("Nsga2Options.num_islands", "must be >= 1");
  if (migration_interval < 1) return FieldError("Nsga2Options.migration_interval", "must be >= 1");
  if (migrants < 0 || migrants >= population_size) {
    return FieldError("Nsga2Options.migrants", "must be in [0, population_size)");
  }
  return absl::OkStatus();
}

json Nsga2Options::ToJson() const {
  return json{{"population_size", population_size},
              {"generations", generations},
              {"crossover_probability", crossover_probability},
              {"crossover_eta", crossover_eta},
              {"mutation_probability",
               mutation_probability.has_value() ? json(*mutation_probability) : json(nullptr)},
              {"mutation_eta", mutation_eta},
              {"num_islands", num_islands},
              {"migration_interval", migration_interval},
              {"migrants", migrants},
              {"seed", seed}};
}

absl::StatusOr<std::unique_ptr<Nsga2>> Nsga2::Create(const Problem& problem,
                                                     const Nsga2Options& options) {
  SPRUNG_RETURN_IF_ERROR(options.Validate());
  SPRUNG_RETURN_IF_ERROR(ValidateProblem(problem));
  return std::unique_ptr<Nsga2>(new Nsga2(problem, options));
}

Nsga2::Nsga2(const Problem& problem, const Nsga2Options& options)
    : problem_(problem),
      options_(options),
      mutation_probability_(options.mutation_probability.value_or(
          1.0 / static_cast<double>(problem.variables.size()))),
      rng_(options.seed),
      islands_(options.num_islands),
      ranks_(options.num_islands) {}

bool Nsga2::Done() const { return generation_ >= options_.generations; }

int Nsga2::Tournament(int island) {
  const RankAndCrowding& rc = ranks_[island];
  const uint64_t n = rc.rank.size();
  const int a = static_cast<int>(rng_.UniformInt(n));
  int b = static_cast<int>(rng_.UniformInt(n - 1));
  if (b >= a) ++b;  // two distinct contestants
  if (rc.rank[a] != rc.rank[b]) return rc.rank[a] < rc.rank[b] ? a : b;
  if (rc.crowding[a] != rc.crowding[b]) return rc.crowding[a] > rc.crowding[b] ? a : b;
  return rng_.Bernoulli(0.5) ? a : b;
}

std::vector<CandidatePoint> Nsga2::Offspring() {
  std::vector<CandidatePoint> batch;
  const size_t n = static_cast<size_t>(options_.population_size);
  for (int island = 0; island < options_.num_islands; ++island) {
    std::vector<std::vector<double>> children;
    if (generation_ == 0) {
      for (size_t k = 0; k < n; ++k) children.push_back(RandomPoint(problem_.variables, rng_));
    } else {
      const std::vector<Individual>& pop = islands_[island];
      while (children.size() < n) {
        std::vector<double> a = pop[Tournament(island)].x;
        std::vector<double> b = pop[Tournament(island)].x;
        SimulatedBinaryCrossover(problem_.variables, options_.crossover_probability,
                                 options_.crossover_eta, rng_, a, b);
        PolynomialMutation(problem_.variables, mutation_probability_, options_.mutation_eta, rng_,
                           a);
        PolynomialMutation(problem_.variables, mutation_probability_, options_.mutation_eta, rng_,
                           b);
        children.push_back(std::move(a));
        if (children.size() < n) children.push_back(std::move(b));
      }
    }
    for (std::vector<double>& x : children) {
      Repair(problem_.variables, x);
      batch.push_back(CandidatePoint{next_id_++, generation_, island, std::move(x)});
    }
  }
  return batch;
}

std::vector<CandidatePoint> Nsga2::Ask() {
  if (!pending_.empty() || Done()) return pending_;
  pending_ = Offspring();
  return pending_;
}

void Nsga2::Survive(int island, std::vector<Individual> offspring) {
  std::vector<Individual> merged = std::move(islands_[island]);
  for (Individual& child : offspring) merged.push_back(std::move(child));
  const size_t n = static_cast<size_t>(options_.population_size);
  if (merged.size() <= n) {  // the initial generation: nothing to choose between
    islands_[island] = std::move(merged);
    return;
  }
  std::vector<Individual> survivors;
  for (const std::vector<int>& front : NonDominatedSort(merged)) {
    if (survivors.size() + front.size() <= n) {
      for (int i : front) survivors.push_back(std::move(merged[i]));
      if (survivors.size() == n) break;
      continue;
    }
    // The front that overflows is cut by crowding distance, most isolated first.
    const std::vector<double> crowding = CrowdingDistance(merged, front);
    std::vector<int> order(front.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return crowding[a] > crowding[b] || (crowding[a] == crowding[b] && a < b);
    });
    for (size_t k = 0; survivors.size() < n; ++k) {
      survivors.push_back(std::move(merged[front[order[k]]]));
    }
    break;
  }
  islands_[island] = std::move(survivors);
}

void Nsga2::Rerank() {
  for (size_t i = 0; i < islands_.size(); ++i) ranks_[i] = ComputeRankAndCrowding(islands_[i]);
}

void Nsga2::Migrate() {
  const int k = options_.num_islands;
  // Emigrants are chosen from every island before any island changes, so the ring has no
  // starting point and the result does not depend on the order islands are visited.
  std::vector<std::vector<Individual>> emigrants(k);
  for (int i = 0; i < k; ++i) {
    const std::vector<int> order = CrowdedOrder(ranks_[i]);
    for (int m = 0; m < options_.migrants; ++m) emigrants[i].push_back(islands_[i][order[m]]);
  }
  for (int i = 0; i < k; ++i) {
    const int target = (i + 1) % k;
    std::vector<Individual>& pop = islands_[target];
    std::set<int64_t> present;
    for (const Individual& ind : pop) present.insert(ind.id);
    const std::vector<int> order = CrowdedOrder(ranks_[target]);
    size_t worst = order.size();
    for (const Individual& immigrant : emigrants[i]) {
      // An individual that has come round the ring to an island holding it already would
      // only duplicate itself.
      if (present.count(immigrant.id) > 0) continue;
      pop[order[--worst]] = immigrant;
    }
  }
}

absl::Status Nsga2::Tell(const std::vector<PointResult>& results) {
  SPRUNG_ASSIGN_OR_RETURN(std::vector<const PointResult*> matched,
                          MatchResults(pending_, results, problem_));
  std::vector<std::vector<Individual>> offspring(options_.num_islands);
  for (size_t i = 0; i < pending_.size(); ++i) {
    offspring[pending_[i].island].push_back(MakeIndividual(pending_[i], *matched[i]));
  }
  for (int island = 0; island < options_.num_islands; ++island) {
    Survive(island, std::move(offspring[island]));
  }
  pending_.clear();
  ++generation_;
  Rerank();
  if (options_.num_islands > 1 && options_.migrants > 0 &&
      generation_ % options_.migration_interval == 0) {
    Migrate();
    Rerank();
  }
  return absl::OkStatus();
}

std::vector<FrontMember> Nsga2::Front() const {
  std::vector<Individual> candidates;
  std::set<int64_t> seen;
  for (const std::vector<Individual>& pop : islands_) {
    for (const Individual& ind : pop) {
      if (ind.ok && ind.total_violation <= 0.0 && seen.insert(ind.id).second) {
        candidates.push_back(ind);
      }
    }
  }
  return NonDominatedFront(candidates);
}

std::string Nsga2::Checkpoint() const {
  json islands = json::array();
  for (const std::vector<Individual>& pop : islands_) {
    json members = json::array();
    for (const Individual& ind : pop) members.push_back(IndividualToJson(ind));
    islands.push_back(members);
  }
  json pending = json::array();
  for (const CandidatePoint& c : pending_) pending.push_back(CandidateToJson(c));
  const json state{{"format", kFormat},
                   {"options", options_.ToJson()},
                   {"problem", ProblemToJson(problem_)},
                   {"generation", generation_},
                   {"next_id", next_id_},
                   {"rng", rng_.StateToHex()},
                   {"islands", islands},
                   {"pending", pending}};
  return state.dump();
}

absl::Status Nsga2::Restore(const std::string& bytes) {
  return RestoreGuard([&]() -> absl::Status {
    const json state = json::parse(bytes);
    SPRUNG_ASSIGN_OR_RETURN(Random::State rng,
                            CheckCheckpointHeader(state, kFormat, options_.ToJson(), problem_));
    std::vector<std::vector<Individual>> islands;
    for (const json& members : state.at("islands")) {
      std::vector<Individual> pop;
      for (const json& m : members) pop.push_back(IndividualFromJson(m));
      islands.push_back(std::move(pop));
    }
    if (static_cast<int>(islands.size()) != options_.num_islands) {
      return absl::InvalidArgumentError("checkpoint has the wrong number of islands");
    }
    std::vector<CandidatePoint> pending;
    for (const json& c : state.at("pending")) pending.push_back(CandidateFromJson(c));
    // Everything parsed: commit, so a bad checkpoint leaves this instance untouched.
    generation_ = state.at("generation").get<int>();
    next_id_ = state.at("next_id").get<int64_t>();
    rng_.set_state(rng);
    islands_ = std::move(islands);
    pending_ = std::move(pending);
    Rerank();
    return absl::OkStatus();
  });
}

}  // namespace sprung::coordinator
