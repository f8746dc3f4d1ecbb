// BuildSweep: one-at-a-time parameter sweeps (docs/references.md, 004), optionally decided by
// TOPSIS per axis.
#include <algorithm>

#include "common/status_macros.h"
#include "coordinator/service/plan_common.h"
#include "coordinator/service/plan_decision.h"
#include "coordinator/service/plan_kinds.h"

namespace sprung::coordinator {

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
                            BuildDecision(s.decision(), f + ".decision", NamesOf(*plan, spec)));
    def.decision = std::move(decision);
  }
  SPRUNG_RETURN_IF_ERROR(FixedPlan(spec, limits, std::move(points), f, plan));
  plan->kind = std::move(def);
  return absl::OkStatus();
}

}  // namespace sprung::coordinator
