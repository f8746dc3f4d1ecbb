#include "coordinator/service/plan_kinds.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/field_error.h"
#include "common/status_macros.h"
#include "common/text/suggest.h"
#include "coordinator/study/fixed_design_algorithm.h"
#include "coordinator/study/weighting_algorithm.h"
#include "google/protobuf/util/json_util.h"
#include "worker/service/convert.h"
#include "worker/sim/evaluate.h"

namespace sprung::coordinator {
namespace {

constexpr int kMaxWeightVectors = 1000;
constexpr int kFixedPointsPerGeneration = 256;  // a long design commits as it goes
const std::vector<double> kDefaultStiffnessFrequencies = {1, 2, 5, 10, 20, 50, 100};

bool Finite(double v) { return std::isfinite(v); }

absl::Status CheckWeights(const google::protobuf::RepeatedField<double>& values, int m,
                          const std::string& field, std::vector<double>* out) {
  if (values.size() != m) {
    return FieldError(field,
                      absl::StrCat("has ", values.size(), " weights for ", m, " objectives"));
  }
  bool any = false;
  for (int i = 0; i < values.size(); ++i) {
    if (!Finite(values[i]) || values[i] < 0) {
      return FieldError(absl::StrCat(field, "[", i, "]"), "must be a finite number >= 0");
    }
    any = any || values[i] > 0;
  }
  if (!any) return FieldError(field, "every weight is zero");
  out->assign(values.begin(), values.end());
  return absl::OkStatus();
}

// The fixed-design plans (DOE, sweep) run every point: a budget below them is refused.
absl::Status FixedPlan(const v1::StudySpec& spec, const SpecLimits& limits,
                       std::vector<FixedPoint> points, const std::string& field,
                       StudyPlan* plan) {
  const int64_t n = static_cast<int64_t>(points.size());
  if (n > limits.max_evaluations) {
    return FieldError(field, absl::StrCat(n, " runs exceed the limit of ", limits.max_evaluations));
  }
  if (spec.max_evaluations() > 0 && spec.max_evaluations() < n) {
    return FieldError("max_evaluations", absl::StrCat(spec.max_evaluations(), " is fewer than the ",
                                                      n, " runs of ", field));
  }
  plan->evaluations_total = n;
  plan->make_algorithm = [problem = plan->problem, points = std::move(points)]()
      -> absl::StatusOr<std::unique_ptr<Algorithm>> {
    return std::make_unique<FixedDesignAlgorithm>(problem, points, kFixedPointsPerGeneration);
  };
  return absl::OkStatus();
}

}  // namespace

int64_t WholeGenerations(int64_t total, int64_t per_generation, int64_t budget) {
  if (budget <= 0) return total;
  return std::min(total, budget / per_generation * per_generation);
}

std::string NotAParameterMessage(const std::string& name, const sim::CompiledModel& model) {
  return absl::StrCat("'", name, "' is not a parameter of model ", model.name(), " ",
                      text::KnownNamesHint(name, model.ParameterNames()));
}

namespace {

const sim::ParameterInfo* FindParameter(const sim::CompiledModel& model, const std::string& name) {
  for (const auto& p : model.parameters()) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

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

absl::Status BuildWeighting(const v1::StudySpec& spec, const SpecLimits& limits,
                            const sim::CompiledModel& model, StudyPlan* plan) {
  const v1::WeightingOptions& w = spec.algorithm().weighting();
  const std::string f = "algorithm.weighting";
  const int m = spec.objectives_size();
  WeightingDef def;
  for (int k = 0; k < w.weights_size(); ++k) {
    std::vector<double> values;
    SPRUNG_RETURN_IF_ERROR(CheckWeights(w.weights(k).values(), m,
                                        absl::StrCat(f, ".weights[", k, "].values"), &values));
    def.weights.push_back(std::move(values));
    def.names.push_back(w.weights(k).name().empty() ? absl::StrCat("w", k) : w.weights(k).name());
  }
  if (w.grid_size() > 0) {
    if (w.grid_size() != m) {
      return FieldError(f + ".grid", absl::StrCat("has ", w.grid_size(), " entries for ", m,
                                                  " objectives (one value list per objective)"));
    }
    int64_t combos = 1;
    for (int i = 0; i < m; ++i) {
      const auto& values = w.grid(i).values();
      if (values.empty()) return FieldError(absl::StrCat(f, ".grid[", i, "].values"), "is empty");
      for (int j = 0; j < values.size(); ++j) {
        if (!Finite(values[j]) || values[j] < 0) {
          return FieldError(absl::StrCat(f, ".grid[", i, "].values[", j, "]"),
                            "must be a finite number >= 0");
        }
      }
      combos *= values.size();
      if (combos > kMaxWeightVectors) break;
    }
    // The Cartesian product, the last objective's value changing fastest.
    for (int64_t c = 0; c < combos && combos <= kMaxWeightVectors; ++c) {
      std::vector<double> vec(m);
      int64_t rest = c;
      for (int i = m - 1; i >= 0; --i) {
        const auto& values = w.grid(i).values();
        vec[i] = values[rest % values.size()];
        rest /= values.size();
      }
      if (std::all_of(vec.begin(), vec.end(), [](double v) { return v == 0; })) {
        return FieldError(f + ".grid", "includes the all-zero weight vector");
      }
      def.names.push_back(absl::StrCat("grid ", absl::StrJoin(vec, ",")));
      def.weights.push_back(std::move(vec));
    }
  }
  if (def.weights.empty()) return FieldError(f, "give weights or a grid of weight vectors");
  if (def.weights.size() > static_cast<size_t>(kMaxWeightVectors)) {
    return FieldError(f, absl::StrCat("more than ", kMaxWeightVectors, " weight vectors"));
  }
  SPRUNG_ASSIGN_OR_RETURN(MigaOptions miga, MigaFromSpec(w.miga(), f + ".miga.", spec, *plan));
  const int64_t k_count = static_cast<int64_t>(def.weights.size());
  const int64_t per_generation = k_count * miga.subpopulation_size * miga.num_islands;
  if (per_generation > limits.max_population) {
    return FieldError(
        f,
        absl::StrCat(k_count, " weight vectors x islands x subpopulation_size = ", per_generation,
                     " candidates a generation, over the limit of ", limits.max_population));
  }
  plan->evaluations_total =
      WholeGenerations(per_generation * miga.generations, per_generation, spec.max_evaluations());
  if (plan->evaluations_total <= 0) {
    return FieldError("max_evaluations", "less than one generation of every weight vector");
  }

  const bool top_mount = model.name() == "quarter_car_top_mount";
  for (int i = 0; i < w.stiffness_frequencies_hz_size(); ++i) {
    if (!top_mount) {
      return FieldError(f + ".stiffness_frequencies_hz",
                        absl::StrCat("model ", model.name(), " has no top mount"));
    }
    const double hz = w.stiffness_frequencies_hz(i);
    if (!Finite(hz) || hz <= 0 || hz > 1e4) {
      return FieldError(absl::StrCat(f, ".stiffness_frequencies_hz[", i, "]"),
                        "must be in (0, 10000] Hz");
    }
    def.stiffness_frequencies_hz.push_back(hz);
  }
  if (top_mount && def.stiffness_frequencies_hz.empty()) {
    def.stiffness_frequencies_hz = kDefaultStiffnessFrequencies;
  }
  if (w.has_stiffness_amplitude()) {
    if (!Finite(w.stiffness_amplitude()) || w.stiffness_amplitude() <= 0 ||
        w.stiffness_amplitude() > 0.1) {
      return FieldError(f + ".stiffness_amplitude", "must be in (0, 0.1] m");
    }
    def.stiffness_amplitude = w.stiffness_amplitude();
  }
  plan->make_algorithm = [problem = plan->problem, miga,
                          weights = def.weights]() -> absl::StatusOr<std::unique_ptr<Algorithm>> {
    SPRUNG_ASSIGN_OR_RETURN(auto a, WeightingAlgorithm::Create(problem, miga, weights));
    return std::unique_ptr<Algorithm>(std::move(a));
  };
  auto probe = plan->make_algorithm();
  if (!probe.ok()) return WithPrefix(probe.status(), f + ": ");
  plan->kind = std::move(def);
  return absl::OkStatus();
}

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

absl::Status BuildSweep(const v1::StudySpec& spec, const SpecLimits& limits,
                        const sim::CompiledModel& model, StudyPlan* plan) {
  const v1::SweepOptions& s = spec.algorithm().sweep();
  const std::string f = "algorithm.sweep";
  if (s.axes_size() == 0) return FieldError(f + ".axes", "at least one axis");
  SweepDef def;
  std::vector<std::string> involved;
  auto involve = [&](const std::string& name, const std::string& field) -> absl::Status {
    if (FindParameter(model, name) == nullptr) {
      return FieldError(field, NotAParameterMessage(name, model));
    }
    if (std::find(involved.begin(), involved.end(), name) == involved.end()) {
      involved.push_back(name);
    }
    return absl::OkStatus();
  };
  for (int i = 0; i < s.axes_size(); ++i) {
    const v1::SweepAxisSpec& a = s.axes(i);
    const std::string af = absl::StrCat(f, ".axes[", i, "]");
    SPRUNG_RETURN_IF_ERROR(involve(a.parameter(), af + ".parameter"));
    analysis::SweepAxis axis;
    axis.parameter = a.parameter();
    axis.start = a.start();
    axis.stop = a.stop();
    if (a.has_step()) axis.step = a.step();
    if (a.has_count()) axis.count = a.count();
    for (const auto& [name, value] : a.hold()) {
      SPRUNG_RETURN_IF_ERROR(involve(name, absl::StrCat(af, ".hold[", name, "]")));
      axis.hold.emplace_back(name, value);
    }
    std::sort(axis.hold.begin(), axis.hold.end());  // map order is not guaranteed
    def.axes.push_back(std::move(axis));
  }
  SPRUNG_ASSIGN_OR_RETURN(std::vector<double> nominal_values, model.Resolve({}));
  analysis::SweepPlanOptions options;
  for (const auto& name : involved) {
    for (size_t p = 0; p < model.parameters().size(); ++p) {
      if (model.parameters()[p].name == name) options.nominal.emplace_back(name, nominal_values[p]);
    }
  }
  options.axes = def.axes;
  SPRUNG_RETURN_IF_ERROR(WithPrefix(options.Validate(), f + "."));
  auto candidates = analysis::PlanSweeps(options);
  if (!candidates.ok()) return WithPrefix(candidates.status(), f + ".");
  def.candidates = std::move(*candidates);

  // Variables: every involved parameter, bounded by the values the sweep gives it.
  plan->problem.variables.clear();
  for (const auto& name : involved) {
    const sim::ParameterInfo* info = FindParameter(model, name);
    Variable v;
    v.name = name;
    v.lower = std::numeric_limits<double>::infinity();
    v.upper = -v.lower;
    for (const auto& c : def.candidates) {
      const double x = c.parameters.at(name);
      if (x < info->min || x > info->max) {
        return FieldError(absl::StrCat(f, ".axes[", c.axis, "]"),
                          absl::StrCat(name, " = ", x, " leaves the valid range [", info->min, ", ",
                                       info->max, "] ", info->unit));
      }
      v.lower = std::min(v.lower, x);
      v.upper = std::max(v.upper, x);
    }
    plan->problem.variables.push_back(std::move(v));
  }
  std::vector<FixedPoint> points;
  for (const auto& c : def.candidates) {
    FixedPoint p;
    p.group = c.axis;
    for (const auto& v : plan->problem.variables) p.x.push_back(c.parameters.at(v.name));
    points.push_back(std::move(p));
  }
  if (s.has_decision()) {
    SPRUNG_ASSIGN_OR_RETURN(DecisionDef decision,
                            BuildDecision(s.decision(), f + ".decision", spec, *plan));
    def.decision = std::move(decision);
  }
  SPRUNG_RETURN_IF_ERROR(FixedPlan(spec, limits, std::move(points), f, plan));
  plan->kind = std::move(def);
  return absl::OkStatus();
}

absl::StatusOr<DecisionDef> BuildDecision(const v1::DecisionSpec& d, const std::string& field,
                                          const v1::StudySpec& spec, const StudyPlan& plan) {
  DecisionDef def;
  if (d.criteria_size() == 0) return FieldError(field + ".criteria", "at least one criterion");
  std::set<std::string> known, seen;
  for (const auto& m : plan.input->metrics) known.insert(m.name);
  for (const auto& v : plan.problem.variables) known.insert(v.name);
  for (int j = 0; j < d.criteria_size(); ++j) {
    const v1::Criterion& c = d.criteria(j);
    const std::string cf = absl::StrCat(field, ".criteria[", j, "]");
    if (!known.count(c.name())) {
      return FieldError(cf + ".name", absl::StrCat("'", c.name(),
                                                   "' is not an objective, "
                                                   "constraint, metric or variable of the study"));
    }
    if (!seen.insert(c.name()).second) {
      return FieldError(cf + ".name", "'" + c.name() + "' repeated");
    }
    analysis::TopsisCriterion t;
    t.name = c.name();
    t.sense = c.sense() == v1::Criterion::BENEFIT ? analysis::CriterionSense::kBenefit
                                                  : analysis::CriterionSense::kCost;
    if (c.has_weight()) {
      if (!Finite(c.weight()) || c.weight() < 0) {
        return FieldError(cf + ".weight", "must be a finite number >= 0");
      }
      t.weight = c.weight();
    }
    def.criteria.push_back(std::move(t));
  }
  switch (d.weighting()) {
    case v1::DecisionSpec::GIVEN: def.options.weighting = analysis::TopsisWeighting::kGiven; break;
    case v1::DecisionSpec::ENTROPY: def.options.weighting = analysis::TopsisWeighting::kEntropy; break;
    case v1::DecisionSpec::AHP: def.options.weighting = analysis::TopsisWeighting::kAhp; break;
    default: def.options.weighting = analysis::TopsisWeighting::kEqual; break;
  }
  const int n = d.criteria_size();
  if (d.weighting() == v1::DecisionSpec::AHP) {
    if (d.ahp_pairwise_size() != n * n) {
      return FieldError(
          field + ".ahp_pairwise",
          absl::StrCat("has ", d.ahp_pairwise_size(), " entries; ", n, " criteria need ", n * n));
    }
    def.options.ahp_pairwise.assign(n, std::vector<double>(n));
    for (int k = 0; k < n * n; ++k) {
      if (!Finite(d.ahp_pairwise(k)) || d.ahp_pairwise(k) <= 0) {
        return FieldError(absl::StrCat(field, ".ahp_pairwise[", k, "]"),
                          "must be a positive number");
      }
      def.options.ahp_pairwise[k / n][k % n] = d.ahp_pairwise(k);
    }
  } else if (d.ahp_pairwise_size() > 0) {
    return FieldError(field + ".ahp_pairwise", "only with weighting AHP");
  }
  SPRUNG_RETURN_IF_ERROR(WithPrefix(def.options.Validate(n), field + "."));
  def.from_front = d.source() == v1::DecisionSpec::FRONT;
  if (!d.sweep_parameter().empty()) {
    if (!spec.algorithm().has_sweep()) {
      return FieldError(field + ".sweep_parameter", "only for sweep studies");
    }
    for (int a = 0; a < spec.algorithm().sweep().axes_size(); ++a) {
      if (spec.algorithm().sweep().axes(a).parameter() == d.sweep_parameter()) {
        def.sweep_axis = a;
        break;
      }
    }
    if (def.sweep_axis < 0) {
      return FieldError(field + ".sweep_parameter",
                        absl::StrCat("'", d.sweep_parameter(), "' is not swept by the study"));
    }
    def.sweep_parameter = d.sweep_parameter();
  }
  google::protobuf::util::JsonPrintOptions json;
  json.preserve_proto_field_names = true;
  if (!google::protobuf::util::MessageToJsonString(d, &def.spec_json, json).ok()) {
    return absl::InternalError("decision: could not be written as JSON");
  }
  return def;
}

absl::Status BuildValidation(const v1::StudySpec& spec, StudyPlan* plan) {
  const v1::ValidationSpec& v = spec.validation();
  const std::string f = "validation";
  if (v.scenarios_size() == 0) {
    if (v.metrics_size() > 0 || v.checks_size() > 0 || v.has_decision() ||
        v.designs() != v1::ValidationSpec::BEST) {
      return FieldError(f + ".scenarios", "at least one validation scenario is required");
    }
    return absl::OkStatus();
  }
  ValidationDef def;
  std::set<std::string> names;
  for (int i = 0; i < v.scenarios_size(); ++i) {
    const std::string& name = v.scenarios(i).name();
    if (name.empty()) {
      return FieldError(absl::StrCat(f, ".scenarios[", i, "].name"), "a name is required");
    }
    if (!names.insert(name).second) {
      return FieldError(absl::StrCat(f, ".scenarios[", i, "].name"), "'" + name + "' repeated");
    }
    def.scenario_names.push_back(name);
  }
  if (v.metrics_size() == 0 && v.checks_size() == 0) {
    return FieldError(f + ".metrics", "at least one metric or check to report");
  }
  std::vector<sim::MetricSpec> metrics;
  std::set<std::string> metric_names;
  for (int i = 0; i < v.metrics_size() + v.checks_size(); ++i) {
    const bool is_check = i >= v.metrics_size();
    const int k = is_check ? i - v.metrics_size() : i;
    const v1::Metric& m = is_check ? v.checks(k).metric() : v.metrics(k);
    const std::string mf = is_check ? absl::StrCat(f, ".checks[", k, "]")
                                    : absl::StrCat(f, ".metrics[", k, "]");
    if (!m.scenario().empty()) {
      return FieldError(mf + (is_check ? ".metric.scenario" : ".scenario"),
                        "leave empty: it is computed on every validation scenario");
    }
    sim::MetricSpec ms = worker::ToSim(m);
    if (is_check) ms.name = v.checks(k).name();
    if (ms.name.empty()) ms.name = is_check ? "" : absl::StrCat(ms.output, "/", ms.kind);
    if (ms.name.empty()) return FieldError(mf + ".name", "a name is required");
    if (!metric_names.insert(ms.name).second) {
      return FieldError(mf + ".name", "'" + ms.name + "' is already the name of another metric");
    }
    if (is_check) {
      const v1::Constraint& c = v.checks(k);
      if (!Finite(c.bound())) return FieldError(mf + ".bound", "must be finite");
      def.checks.push_back({c.name(), c.op() == v1::Constraint::LESS_EQUAL, c.bound()});
    } else {
      def.metric_names.push_back(ms.name);
    }
    metrics.push_back(std::move(ms));
  }
  for (int i = 0; i < v.scenarios_size(); ++i) {
    auto input = std::make_shared<sim::EvaluateInput>();
    input->model = plan->input->model;
    input->scenarios.push_back(worker::ToSim(v.scenarios(i)));
    input->metrics = metrics;
    auto prepared = sim::Prepare(*input);
    if (!prepared.ok()) {
      std::string msg(prepared.status().message());
      if (absl::StartsWith(msg, "metrics[")) {
        const size_t close = msg.find(']');
        const int k = std::stoi(msg.substr(8, close - 8));
        msg = (k < v.metrics_size() ? absl::StrCat(f, ".metrics[", k, "]")
                                    : absl::StrCat(f, ".checks[", k - v.metrics_size(), "].metric")) +
              msg.substr(close + 1);
      } else if (absl::StartsWith(msg, "scenarios[0]")) {
        msg = absl::StrCat(f, ".scenarios[", i, "]", msg.substr(12));
      } else {
        msg = absl::StrCat(f, ".scenarios[", i, "]: ", msg);
      }
      return absl::Status(prepared.status().code(), msg);
    }
    def.inputs.push_back(std::move(input));
  }
  switch (v.designs()) {
    case v1::ValidationSpec::FRONT: def.designs = ValidationDef::Designs::kFront; break;
    case v1::ValidationSpec::TOPSIS: def.designs = ValidationDef::Designs::kTopsis; break;
    default: def.designs = ValidationDef::Designs::kBest; break;
  }
  if (def.designs == ValidationDef::Designs::kTopsis) {
    SPRUNG_ASSIGN_OR_RETURN(DecisionDef decision,
                            BuildDecision(v.decision(), f + ".decision", spec, *plan));
    def.decision = std::move(decision);
  } else if (v.has_decision()) {
    return FieldError(f + ".decision", "only with designs: TOPSIS");
  }
  plan->validation = std::move(def);
  return absl::OkStatus();
}

}  // namespace sprung::coordinator
