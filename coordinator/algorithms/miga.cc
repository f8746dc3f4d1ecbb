#include "coordinator/algorithms/miga.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "absl/strings/str_cat.h"
#include "common/field_error.h"
#include "common/status_macros.h"
#include "coordinator/algorithms/batch.h"
#include "coordinator/algorithms/state_codec.h"
#include "coordinator/algorithms/variables.h"

namespace sprung::coordinator {
namespace {

using nlohmann::json;

constexpr char kFormat[] = "sprung.miga.v1";
constexpr double kInf = std::numeric_limits<double>::infinity();

bool InUnit(double v) { return v >= 0.0 && v <= 1.0; }

absl::Status CheckVector(const std::vector<double>& v, const std::string& field, int expected,
                         bool positive) {
  if (!v.empty() && static_cast<int>(v.size()) != expected) {
    return FieldError(absl::StrCat("MigaOptions.", field),
                      absl::StrCat("has ", v.size(), " values, the problem needs ", expected,
                                   " (or none for all 1)"));
  }
  for (size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || (positive && !(v[i] > 0.0))) {
      return FieldError(absl::StrCat("MigaOptions.", field, "[", i, "]"),
                        positive ? "must be finite and > 0" : "must be finite");
    }
  }
  return absl::OkStatus();
}

double At(const std::vector<double>& v, size_t i) { return v.empty() ? 1.0 : v[i]; }

}  // namespace

absl::Status MigaOptions::Validate() const {
  if (num_islands < 1) return FieldError("MigaOptions.num_islands", "must be >= 1");
  if (subpopulation_size < 2) return FieldError("MigaOptions.subpopulation_size", "must be >= 2");
  if (generations < 1) return FieldError("MigaOptions.generations", "must be >= 1");
  if (!InUnit(crossover_rate)) return FieldError("MigaOptions.crossover_rate", "must be in [0, 1]");
  if (!InUnit(mutation_rate)) return FieldError("MigaOptions.mutation_rate", "must be in [0, 1]");
  if (!InUnit(migration_rate)) return FieldError("MigaOptions.migration_rate", "must be in [0, 1]");
  if (migration_interval < 1) return FieldError("MigaOptions.migration_interval", "must be >= 1");
  if (elite_size < 0 || elite_size > subpopulation_size) {
    return FieldError("MigaOptions.elite_size", "must be in [0, subpopulation_size]");
  }
  if (!(relative_tournament_size > 0.0 && relative_tournament_size <= 1.0)) {
    return FieldError("MigaOptions.relative_tournament_size", "must be in (0, 1]");
  }
  if (gene_size < 1 || gene_size > 52) {
    return FieldError("MigaOptions.gene_size", "must be in [1, 52]");
  }
  if (!std::isfinite(penalty_base) || penalty_base < 0.0) {
    return FieldError("MigaOptions.penalty_base", "must be finite and >= 0");
  }
  if (!std::isfinite(penalty_multiplier) || penalty_multiplier < 0.0) {
    return FieldError("MigaOptions.penalty_multiplier", "must be finite and >= 0");
  }
  if (!std::isfinite(penalty_exponent) || !(penalty_exponent > 0.0)) {
    return FieldError("MigaOptions.penalty_exponent", "must be finite and > 0");
  }
  return absl::OkStatus();
}

absl::Status MigaOptions::ValidateFor(const Problem& problem) const {
  SPRUNG_RETURN_IF_ERROR(Validate());
  SPRUNG_RETURN_IF_ERROR(
      CheckVector(objective_weights, "objective_weights", problem.num_objectives, false));
  SPRUNG_RETURN_IF_ERROR(
      CheckVector(constraint_weights, "constraint_weights", problem.num_constraints, true));
  return CheckVector(constraint_scales, "constraint_scales", problem.num_constraints, true);
}

json MigaOptions::ToJson() const {
  return json{{"num_islands", num_islands},
              {"subpopulation_size", subpopulation_size},
              {"generations", generations},
              {"crossover_rate", crossover_rate},
              {"mutation_rate", mutation_rate},
              {"migration_rate", migration_rate},
              {"migration_interval", migration_interval},
              {"elite_size", elite_size},
              {"relative_tournament_size", relative_tournament_size},
              {"gene_size", gene_size},
              {"gray_code", gray_code},
              {"objective_weights", objective_weights},
              {"constraint_handling",
               constraint_handling == ConstraintHandling::kPenalty ? "penalty" : "feasibility"},
              {"penalty_base", penalty_base},
              {"penalty_multiplier", penalty_multiplier},
              {"penalty_exponent", penalty_exponent},
              {"constraint_weights", constraint_weights},
              {"constraint_scales", constraint_scales},
              {"seed", seed}};
}

absl::StatusOr<std::unique_ptr<Miga>> Miga::Create(const Problem& problem,
                                                   const MigaOptions& options) {
  SPRUNG_RETURN_IF_ERROR(ValidateProblem(problem));
  SPRUNG_RETURN_IF_ERROR(options.ValidateFor(problem));
  return std::unique_ptr<Miga>(new Miga(problem, options));
}

Miga::Miga(const Problem& problem, const MigaOptions& options)
    : problem_(problem),
      options_(options),
      coding_(problem.variables, options.gene_size, options.gray_code),
      rng_(options.seed),
      islands_(options.num_islands) {}

bool Miga::Done() const { return generation_ >= options_.generations; }

double Miga::WeightedViolation(const Individual& ind) const {
  double sum = 0.0;
  for (size_t i = 0; i < ind.violations.size(); ++i) {
    sum +=
        ind.violations[i] * At(options_.constraint_weights, i) / At(options_.constraint_scales, i);
  }
  return sum;
}

double Miga::Fitness(const Individual& ind) const {
  if (!ind.ok) return kInf;
  double f = 0.0;
  for (size_t j = 0; j < ind.objectives.size(); ++j) {
    f += At(options_.objective_weights, j) * ind.objectives[j];
  }
  if (options_.constraint_handling == ConstraintHandling::kPenalty && ind.total_violation > 0.0) {
    f += options_.penalty_base +
         options_.penalty_multiplier * std::pow(WeightedViolation(ind), options_.penalty_exponent);
  }
  return f;
}

bool Miga::Better(const Individual& a, const Individual& b) const {
  if (a.ok != b.ok) return a.ok;
  if (a.ok && options_.constraint_handling == ConstraintHandling::kFeasibility) {
    const bool a_feasible = a.total_violation <= 0.0;
    const bool b_feasible = b.total_violation <= 0.0;
    if (a_feasible != b_feasible) return a_feasible;
    if (!a_feasible) {
      const double va = WeightedViolation(a);
      const double vb = WeightedViolation(b);
      if (va != vb) return va < vb;
    }
  }
  const double fa = Fitness(a);
  const double fb = Fitness(b);
  if (fa != fb) return fa < fb;
  return a.id < b.id;  // the older evaluation wins ties: a total order, so sorting is unique
}

void Miga::SortBestFirst(std::vector<Member>& members) const {
  std::sort(members.begin(), members.end(),
            [this](const Member& a, const Member& b) { return Better(a.ind, b.ind); });
}

const Miga::Member& Miga::Tournament(const std::vector<Member>& island) {
  const int n = static_cast<int>(island.size());
  const int size =
      std::max(2, static_cast<int>(std::lround(options_.relative_tournament_size * n)));
  // Contestants are drawn with replacement, as Isight's tournament allows duplicates.
  const Member* winner = &island[rng_.UniformInt(n)];
  for (int k = 1; k < size; ++k) {
    const Member* rival = &island[rng_.UniformInt(n)];
    if (Better(rival->ind, winner->ind)) winner = rival;
  }
  return *winner;
}

void Miga::Breed(int island, std::vector<Chromosome>& children) {
  const std::vector<Member>& pop = islands_[island];
  const size_t n = static_cast<size_t>(options_.subpopulation_size);
  const int bits = coding_.num_bits();
  while (children.size() < n) {
    Chromosome a = Tournament(pop).genes;
    Chromosome b = Tournament(pop).genes;
    if (bits > 1 && rng_.Bernoulli(options_.crossover_rate)) {
      // Two-point crossover: swap the segment [cut1, cut2) between the parents.
      int cut1 = static_cast<int>(rng_.UniformInt(bits));
      int cut2 = static_cast<int>(rng_.UniformInt(bits));
      if (cut1 > cut2) std::swap(cut1, cut2);
      for (int k = cut1; k < cut2; ++k) std::swap(a[k], b[k]);
    }
    for (Chromosome* c : {&a, &b}) {
      for (uint8_t& bit : *c) {
        if (rng_.Bernoulli(options_.mutation_rate)) bit ^= 1;
      }
    }
    children.push_back(std::move(a));
    if (children.size() < n) children.push_back(std::move(b));
  }
}

std::vector<CandidatePoint> Miga::Ask() {
  if (!pending_.empty() || Done()) return pending_;
  for (int island = 0; island < options_.num_islands; ++island) {
    std::vector<Chromosome> children;
    if (generation_ == 0) {
      for (int k = 0; k < options_.subpopulation_size; ++k) {
        Chromosome c(coding_.num_bits());
        for (uint8_t& bit : c) bit = static_cast<uint8_t>(rng_.Next() >> 63);
        children.push_back(std::move(c));
      }
    } else {
      Breed(island, children);
    }
    for (Chromosome& c : children) {
      pending_.push_back(CandidatePoint{next_id_++, generation_, island, coding_.Decode(c)});
      pending_genes_.push_back(std::move(c));
    }
  }
  return pending_;
}

void Miga::Migrate() {
  const int k = options_.num_islands;
  const int count =
      static_cast<int>(std::lround(options_.migration_rate * options_.subpopulation_size));
  if (k < 2 || count == 0) return;
  // Emigrants are copied from every island before any changes, so the ring has no start.
  std::vector<std::vector<Member>> emigrants(k);
  for (int i = 0; i < k; ++i) {
    emigrants[i].assign(islands_[i].begin(), islands_[i].begin() + count);
  }
  for (int i = 0; i < k; ++i) {
    std::vector<Member>& pop = islands_[(i + 1) % k];
    std::set<int64_t> present;
    for (const Member& m : pop) present.insert(m.ind.id);
    size_t worst = pop.size();
    for (const Member& immigrant : emigrants[i]) {
      if (present.count(immigrant.ind.id) > 0) continue;  // back round the ring: no copies
      pop[--worst] = immigrant;
    }
    SortBestFirst(pop);
  }
}

absl::Status Miga::Tell(const std::vector<PointResult>& results) {
  SPRUNG_ASSIGN_OR_RETURN(std::vector<const PointResult*> matched,
                          MatchResults(pending_, results, problem_));
  std::vector<std::vector<Member>> offspring(options_.num_islands);
  for (size_t i = 0; i < pending_.size(); ++i) {
    Member m{MakeIndividual(pending_[i], *matched[i]), std::move(pending_genes_[i])};
    if (m.ind.ok && (!best_.has_value() || Better(m.ind, best_->ind))) best_ = m;
    offspring[pending_[i].island].push_back(std::move(m));
  }
  const size_t n = static_cast<size_t>(options_.subpopulation_size);
  for (int island = 0; island < options_.num_islands; ++island) {
    // The elite of the old island competes with the children for the n places.
    std::vector<Member>& pop = islands_[island];
    const size_t elite = std::min(pop.size(), static_cast<size_t>(options_.elite_size));
    std::vector<Member> next(pop.begin(), pop.begin() + elite);
    for (Member& m : offspring[island]) next.push_back(std::move(m));
    SortBestFirst(next);
    next.resize(std::min(next.size(), n));
    pop = std::move(next);
  }
  pending_.clear();
  pending_genes_.clear();
  ++generation_;
  if (generation_ % options_.migration_interval == 0) Migrate();
  return absl::OkStatus();
}

std::vector<FrontMember> Miga::Front() const {
  if (!best_.has_value()) return {};
  const Individual& b = best_->ind;
  return {FrontMember{b.id, b.x, b.objectives, b.violations}};
}

std::vector<Individual> Miga::Population(int island) const {
  std::vector<Individual> out;
  for (const Member& m : islands_[island]) out.push_back(m.ind);
  return out;
}

namespace {

json MemberToJson(const Individual& ind, const Chromosome& genes) {
  json j = IndividualToJson(ind);
  j["genes"] = BinaryCoding::ToString(genes);
  return j;
}

}  // namespace

std::string Miga::Checkpoint() const {
  json islands = json::array();
  for (const std::vector<Member>& pop : islands_) {
    json members = json::array();
    for (const Member& m : pop) members.push_back(MemberToJson(m.ind, m.genes));
    islands.push_back(members);
  }
  json pending = json::array();
  for (size_t i = 0; i < pending_.size(); ++i) {
    json c = CandidateToJson(pending_[i]);
    c["genes"] = BinaryCoding::ToString(pending_genes_[i]);
    pending.push_back(c);
  }
  const json state{
      {"format", kFormat},
      {"options", options_.ToJson()},
      {"problem", ProblemToJson(problem_)},
      {"generation", generation_},
      {"next_id", next_id_},
      {"rng", rng_.StateToHex()},
      {"islands", islands},
      {"pending", pending},
      {"best", best_.has_value() ? MemberToJson(best_->ind, best_->genes) : json(nullptr)}};
  return state.dump();
}

absl::Status Miga::Restore(const std::string& bytes) {
  return RestoreGuard([&]() -> absl::Status {
    const json state = json::parse(bytes);
    SPRUNG_ASSIGN_OR_RETURN(Random::State rng,
                            CheckCheckpointHeader(state, kFormat, options_.ToJson(), problem_));
    const auto genes_of = [&](const json& j) {
      Chromosome c = BinaryCoding::FromString(j.at("genes").get<std::string>());
      if (static_cast<int>(c.size()) != coding_.num_bits()) {
        throw std::invalid_argument("chromosome has the wrong number of bits");
      }
      return c;
    };
    std::vector<std::vector<Member>> islands;
    for (const json& members : state.at("islands")) {
      std::vector<Member> pop;
      for (const json& m : members) pop.push_back(Member{IndividualFromJson(m), genes_of(m)});
      islands.push_back(std::move(pop));
    }
    if (static_cast<int>(islands.size()) != options_.num_islands) {
      return absl::InvalidArgumentError("checkpoint has the wrong number of islands");
    }
    std::vector<CandidatePoint> pending;
    std::vector<Chromosome> pending_genes;
    for (const json& c : state.at("pending")) {
      pending.push_back(CandidateFromJson(c));
      pending_genes.push_back(genes_of(c));
    }
    std::optional<Member> best;
    if (!state.at("best").is_null()) {
      best = Member{IndividualFromJson(state.at("best")), genes_of(state.at("best"))};
    }
    // Everything parsed: commit, so a bad checkpoint leaves this instance untouched.
    generation_ = state.at("generation").get<int>();
    next_id_ = state.at("next_id").get<int64_t>();
    rng_.set_state(rng);
    islands_ = std::move(islands);
    pending_ = std::move(pending);
    pending_genes_ = std::move(pending_genes);
    best_ = std::move(best);
    return absl::OkStatus();
  });
}

}  // namespace sprung::coordinator
