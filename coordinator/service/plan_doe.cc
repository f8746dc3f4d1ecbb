// BuildDoe: a designed experiment (the full factorial rig study, docs/references.md, 003, and
// the other designs of analysis/doe_design.h) with its regression/ANOVA and response goals.
#include "absl/strings/str_split.h"
#include "common/status_macros.h"
#include "coordinator/service/plan_common.h"
#include "coordinator/service/plan_kinds.h"

namespace sprung::coordinator {
namespace {

// Number of products of distinct factors of order 1..max_order (0: all) among k factors.
int64_t DefaultTermCount(int k, int max_order) {
  const int top = max_order <= 0 ? k : std::min(k, max_order);
  int64_t count = 0, binom = 1;
  for (int r = 1; r <= top; ++r) {
    binom = binom * (k - r + 1) / r;
    count += binom;
  }
  return count;
}

}  // namespace

absl::Status BuildDoe(const v1::StudySpec& spec, const SpecLimits& limits, StudyPlan* plan) {
  const v1::DoeOptions& d = spec.algorithm().doe();
  const std::string f = "algorithm.doe";
  DoeDef def;
  std::vector<analysis::DoeFactor> factors;
  for (const auto& v : plan->problem.variables) factors.push_back({v.name, v.lower, v.upper, 2});
  int blocks = 1;
  if (d.design() == v1::DoeOptions::FULL_FACTORIAL) {
    if (d.has_points() || d.centered()) {
      return FieldError(f + (d.has_points() ? ".points" : ".centered"),
                        "only for the LATIN_HYPERCUBE design");
    }
    analysis::FullFactorialOptions o;
    if (d.has_levels()) {
      if (d.levels() < 2 || d.levels() > 100) {
        return FieldError(f + ".levels", "must be in [2, 100]");
      }
      for (auto& fa : factors) fa.levels = d.levels();
    }
    o.factors = factors;
    o.replicates = d.has_replicates() ? d.replicates() : 1;
    o.blocks = d.has_blocks() ? d.blocks() : 1;
    o.randomize = d.has_randomize() ? d.randomize() : true;
    o.seed = spec.seed();
    SPRUNG_RETURN_IF_ERROR(WithPrefix(o.Validate(), f + ": "));
    double runs = o.replicates;
    for (const auto& fa : factors) runs *= fa.levels;
    if (runs > static_cast<double>(limits.max_evaluations)) {
      return FieldError(f,
                        absl::StrCat(runs, " runs exceed the limit of ", limits.max_evaluations));
    }
    auto design = analysis::FullFactorial(o);
    if (!design.ok()) return WithPrefix(design.status(), f + ": ");
    def.design = std::move(*design);
    blocks = o.blocks;
  } else {
    for (const char* only : {"levels", "replicates", "blocks", "randomize"}) {
      const bool set = (std::string(only) == "levels" && d.has_levels()) ||
                       (std::string(only) == "replicates" && d.has_replicates()) ||
                       (std::string(only) == "blocks" && d.has_blocks()) ||
                       (std::string(only) == "randomize" && d.has_randomize());
      if (set) return FieldError(absl::StrCat(f, ".", only), "only for the FULL_FACTORIAL design");
    }
    analysis::LatinHypercubeOptions o;
    o.factors = factors;
    o.points = d.has_points() ? d.points() : 10;
    o.centered = d.centered();
    o.seed = spec.seed();
    if (o.points < 1 || o.points > limits.max_evaluations) {
      return FieldError(f + ".points",
                        absl::StrCat("must be in [1, ", limits.max_evaluations, "]"));
    }
    SPRUNG_RETURN_IF_ERROR(WithPrefix(o.Validate(), f + ": "));
    auto design = analysis::LatinHypercube(o);
    if (!design.ok()) return WithPrefix(design.status(), f + ": ");
    def.design = std::move(*design);
  }

  std::set<std::string> factor_names;
  for (const auto& fa : factors) factor_names.insert(fa.name);
  for (int i = 0; i < d.terms_size(); ++i) {
    std::vector<std::string> term = absl::StrSplit(d.terms(i), '*');
    for (const auto& name : term) {
      if (!factor_names.count(name)) {
        return FieldError(absl::StrCat(f, ".terms[", i, "]"),
                          absl::StrCat("'", name, "' is not a variable of the study"));
      }
    }
    def.analysis.terms.push_back(std::move(term));
  }
  def.analysis.max_order = d.max_order();
  if (d.has_alpha()) def.analysis.alpha = d.alpha();
  SPRUNG_RETURN_IF_ERROR(WithPrefix(def.analysis.Validate(), f + "."));
  const int64_t columns =
      1 + (blocks - 1) +
      (d.terms_size() > 0 ? d.terms_size()
                          : DefaultTermCount(static_cast<int>(factors.size()), d.max_order()));
  const int64_t runs = static_cast<int64_t>(def.design.runs.size());
  if (runs < columns) {
    return FieldError(f, absl::StrCat(runs, " runs cannot estimate the model's ", columns,
                                      " columns: add replicates or levels, or fewer terms"));
  }

  for (int i = 0; i < d.optimize_size(); ++i) {
    const v1::ResponseGoalSpec& g = d.optimize(i);
    const std::string gf = absl::StrCat(f, ".optimize[", i, "]");
    ResponseGoalDef goal;
    goal.objective = -1;
    for (size_t j = 0; j < plan->objectives.size(); ++j) {
      if (plan->objectives[j].name == g.response()) goal.objective = static_cast<int>(j);
    }
    if (goal.objective < 0) {
      return FieldError(gf + ".response", absl::StrCat("'", g.response(), "' is not an objective"));
    }
    goal.goal = g.goal() == v1::ResponseGoalSpec::MAXIMIZE ? analysis::DesirabilityGoal::kMaximize
                : g.goal() == v1::ResponseGoalSpec::TARGET ? analysis::DesirabilityGoal::kTarget
                                                           : analysis::DesirabilityGoal::kMinimize;
    if (g.has_lower()) goal.lower = g.lower();
    if (g.has_target()) goal.target = g.target();
    if (g.has_upper()) goal.upper = g.upper();
    for (const auto& [name, v] : {std::pair{"lower", goal.lower}, std::pair{"target", goal.target},
                                  std::pair{"upper", goal.upper}}) {
      if (v && !Finite(*v)) return FieldError(absl::StrCat(gf, ".", name), "must be finite");
    }
    if (goal.goal == analysis::DesirabilityGoal::kTarget && !goal.target) {
      return FieldError(gf + ".target", "a TARGET goal needs a target");
    }
    if (goal.lower && goal.upper && *goal.lower >= *goal.upper) {
      return FieldError(gf + ".lower", "must be below upper");
    }
    goal.importance = g.has_importance() ? g.importance() : 1.0;
    if (!Finite(goal.importance) || goal.importance <= 0) {
      return FieldError(gf + ".importance", "must be a positive number");
    }
    def.goals.push_back(goal);
  }

  std::vector<FixedPoint> points;
  for (const auto& run : def.design.runs) points.push_back({run.values, run.block - 1});
  SPRUNG_RETURN_IF_ERROR(FixedPlan(spec, limits, std::move(points), f, plan));
  plan->kind = std::move(def);
  return absl::OkStatus();
}

}  // namespace sprung::coordinator
