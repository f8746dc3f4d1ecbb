#include "coordinator/service/plan_builder.h"

#include <cmath>
#include <set>
#include <utility>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "coordinator/service/plan_common.h"
#include "coordinator/service/plan_kinds.h"
#include "worker/service/convert.h"
#include "worker/sim/evaluate.h"
#include "worker/sim/models/compiled_model.h"

namespace sprung::coordinator {
namespace {

// The evaluation input lists objectives' metrics first, then constraints', then the extra
// ones; sim::Prepare names them "metrics[k]", which this maps back to the spec's own field.
absl::Status RenameMetricField(const absl::Status& s, const v1::StudySpec& spec) {
  const std::string msg(s.message());
  if (!absl::StartsWith(msg, "metrics[")) return s;
  const size_t close = msg.find(']');
  int k = 0;
  if (close == std::string::npos || !absl::SimpleAtoi(msg.substr(8, close - 8), &k)) return s;
  const int no = spec.objectives_size();
  const int nc = spec.constraints_size();
  std::string field;
  if (k < no) {
    field = absl::StrCat("objectives[", k, "].metric");
  } else if (k < no + nc) {
    field = absl::StrCat("constraints[", k - no, "].metric");
  } else {
    field = absl::StrCat("metrics[", k - no - nc, "]");
  }
  return absl::Status(s.code(), field + msg.substr(close + 1));
}

absl::Status CheckVariables(const v1::StudySpec& spec, const sim::CompiledModel& model,
                            const SpecLimits& limits, std::vector<Variable>* out) {
  if (spec.variables_size() == 0) {
    return FieldError("variables", "at least one design variable is required");
  }
  if (spec.variables_size() > limits.max_variables) {
    return FieldError("variables",
                      absl::StrCat(spec.variables_size(), " variables exceed the limit of ",
                                   limits.max_variables));
  }
  std::set<std::string> seen;
  for (int i = 0; i < spec.variables_size(); ++i) {
    const v1::DesignVariable& v = spec.variables(i);
    const std::string f = absl::StrCat("variables[", i, "]");
    const sim::ParameterInfo* info = nullptr;
    for (const auto& p : model.parameters()) {
      if (p.name == v.name()) info = &p;
    }
    if (info == nullptr) {
      return FieldError(f + ".name", NotAParameterMessage(v.name(), model));
    }
    if (!seen.insert(v.name()).second) {
      return FieldError(f + ".name", "'" + v.name() + "' repeated");
    }
    Variable var;
    var.name = v.name();
    var.integer = v.integer();
    var.lower = v.lower();
    var.upper = v.upper();
    for (int l = 0; l < v.levels_size(); ++l) {
      if (!Finite(v.levels(l))) {
        return FieldError(absl::StrCat(f, ".levels[", l, "]"), "must be finite");
      }
      var.levels.push_back(v.levels(l));
    }
    if (!var.levels.empty() && var.lower == 0.0 && var.upper == 0.0) {
      var.lower = *std::min_element(var.levels.begin(), var.levels.end());
      var.upper = *std::max_element(var.levels.begin(), var.levels.end());
    }
    if (!Finite(var.lower)) return FieldError(f + ".lower", "must be finite");
    if (!Finite(var.upper)) return FieldError(f + ".upper", "must be finite");
    if (var.lower > var.upper) {
      return FieldError(f + ".lower",
                        absl::StrCat(var.lower, " is greater than upper ", var.upper));
    }
    if (var.levels.empty() && var.lower == var.upper) {
      return FieldError(f + ".upper", "equals lower: a fixed value belongs in model.parameters");
    }
    if (var.lower < info->min || var.upper > info->max) {
      return FieldError(
          f, absl::StrCat("[", var.lower, ", ", var.upper, "] leaves the valid range [", info->min,
                          ", ", info->max, "] ", info->unit, " of ", info->name));
    }
    for (double level : var.levels) {
      if (level < var.lower || level > var.upper) {
        return FieldError(f + ".levels",
                          absl::StrCat(level, " is outside [", var.lower, ", ", var.upper, "]"));
      }
    }
    if (var.integer && std::ceil(var.lower) > std::floor(var.upper)) {
      return FieldError(f, "integer variable has no whole number between lower and upper");
    }
    out->push_back(std::move(var));
  }
  return absl::OkStatus();
}

// Names objectives, constraints and extra metrics (each becomes a metric key) and fills the
// plan's definitions.
absl::Status CheckGoals(const v1::StudySpec& spec, const SpecLimits& limits, StudyPlan* plan,
                        sim::EvaluateInput* input) {
  if (spec.objectives_size() == 0) {
    return FieldError("objectives", "at least one objective is required");
  }
  if (spec.objectives_size() > limits.max_objectives) {
    return FieldError("objectives", absl::StrCat("more than ", limits.max_objectives));
  }
  if (spec.constraints_size() > limits.max_constraints) {
    return FieldError("constraints", absl::StrCat("more than ", limits.max_constraints));
  }
  std::set<std::string> names;
  auto claim = [&](const std::string& field, const std::string& name) -> absl::Status {
    if (name.empty()) return FieldError(field, "a name is required");
    if (name.size() > limits.max_name_length) return FieldError(field, "name too long");
    if (!names.insert(name).second) {
      return FieldError(field, "'" + name +
                                   "' is already the name of another objective, "
                                   "constraint or metric");
    }
    return absl::OkStatus();
  };
  for (int i = 0; i < spec.objectives_size(); ++i) {
    const v1::Objective& o = spec.objectives(i);
    const std::string f = absl::StrCat("objectives[", i, "]");
    SPRUNG_RETURN_IF_ERROR(claim(f + ".name", o.name()));
    ObjectiveDef d;
    d.name = o.name();
    d.maximize = o.sense() == v1::Objective::MAXIMIZE;
    d.weight = o.has_weight() ? o.weight() : 1.0;
    if (!Finite(d.weight)) return FieldError(f + ".weight", "must be finite");
    d.normalize_by_nominal = o.normalize_by_nominal();
    plan->objectives.push_back(d);
    sim::MetricSpec m = worker::ToSim(o.metric());
    m.name = o.name();
    input->metrics.push_back(std::move(m));
  }
  for (int i = 0; i < spec.constraints_size(); ++i) {
    const v1::Constraint& c = spec.constraints(i);
    const std::string f = absl::StrCat("constraints[", i, "]");
    SPRUNG_RETURN_IF_ERROR(claim(f + ".name", c.name()));
    if (!Finite(c.bound())) return FieldError(f + ".bound", "must be finite");
    if (c.has_weight() && !(Finite(c.weight()) && c.weight() > 0)) {
      return FieldError(f + ".weight", "must be a positive number");
    }
    if (c.has_scale() && !(Finite(c.scale()) && c.scale() > 0)) {
      return FieldError(f + ".scale", "must be a positive number");
    }
    ConstraintDef d;
    d.name = c.name();
    d.less_equal = c.op() == v1::Constraint::LESS_EQUAL;
    d.bound = c.bound();
    plan->constraints.push_back(d);
    sim::MetricSpec m = worker::ToSim(c.metric());
    m.name = c.name();
    input->metrics.push_back(std::move(m));
  }
  for (int i = 0; i < spec.metrics_size(); ++i) {
    sim::MetricSpec m = worker::ToSim(spec.metrics(i));
    m.name = MetricName(m);
    SPRUNG_RETURN_IF_ERROR(claim(absl::StrCat("metrics[", i, "].name"), m.name));
    input->metrics.push_back(std::move(m));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::unique_ptr<StudyPlan>> BuildStudyPlan(const v1::StudySpec& spec,
                                                          const std::string& study_id,
                                                          const SpecLimits& limits) {
  if (spec.name().size() > limits.max_name_length) {
    return FieldError("name", absl::StrCat("longer than ", limits.max_name_length, " characters"));
  }
  if (spec.algorithm().has_identification()) {
    return BuildIdentificationPlan(spec, study_id, limits);
  }
  if (spec.max_evaluations() < 0 || spec.max_evaluations() > limits.max_evaluations) {
    return FieldError("max_evaluations", absl::StrCat(spec.max_evaluations(), " is outside [0, ",
                                                      limits.max_evaluations, "]"));
  }
  if (spec.batch_size() < 0 || spec.batch_size() > limits.max_batch_size) {
    return FieldError("batch_size", absl::StrCat(spec.batch_size(), " is outside [0, ",
                                                 limits.max_batch_size, "]"));
  }
  auto plan = std::make_unique<StudyPlan>();
  plan->study_id = study_id;
  plan->batch_size = spec.batch_size();  // 0: sized to the simulation's cost per generation

  auto input = std::make_shared<sim::EvaluateInput>();
  input->model = worker::ToSim(spec.model());
  for (const auto& s : spec.scenarios()) input->scenarios.push_back(worker::ToSim(s));
  SPRUNG_RETURN_IF_ERROR(CheckGoals(spec, limits, plan.get(), input.get()));

  // Prepare checks the model, scenarios and metrics without simulating.
  if (auto prepared = sim::Prepare(*input); !prepared.ok()) {
    return RenameMetricField(prepared.status(), spec);
  }
  SPRUNG_ASSIGN_OR_RETURN(auto compiled, sim::CompiledModel::Compile(input->model));
  if (spec.algorithm().has_sweep()) {
    // A sweep's variables are its axes' and held parameters (BuildSweep).
    if (spec.variables_size() > 0) {
      return FieldError("variables",
                        "a sweep study takes its variables from algorithm.sweep.axes; "
                        "leave variables empty");
    }
  } else {
    SPRUNG_RETURN_IF_ERROR(CheckVariables(spec, *compiled, limits, &plan->problem.variables));
  }

  plan->problem.num_objectives = spec.objectives_size();
  plan->problem.num_constraints = spec.constraints_size();
  if (spec.hypervolume_reference_size() > 0) {
    if (spec.hypervolume_reference_size() != spec.objectives_size()) {
      return FieldError("hypervolume_reference",
                        absl::StrCat("has ", spec.hypervolume_reference_size(), " values for ",
                                     spec.objectives_size(), " objectives"));
    }
    for (int i = 0; i < spec.hypervolume_reference_size(); ++i) {
      if (!Finite(spec.hypervolume_reference(i))) {
        return FieldError(absl::StrCat("hypervolume_reference[", i, "]"), "must be finite");
      }
      plan->reference_point.push_back(spec.hypervolume_reference(i));
    }
  }
  plan->input = std::move(input);
  plan->max_evaluations = spec.max_evaluations();
  const v1::AlgorithmSpec& algorithm = spec.algorithm();
  if (algorithm.has_weighting()) {
    SPRUNG_RETURN_IF_ERROR(BuildWeighting(spec, limits, *compiled, plan.get()));
  } else if (algorithm.has_doe()) {
    SPRUNG_RETURN_IF_ERROR(BuildDoe(spec, limits, plan.get()));
  } else if (algorithm.has_sweep()) {
    SPRUNG_RETURN_IF_ERROR(BuildSweep(spec, limits, *compiled, plan.get()));
  } else {
    SPRUNG_RETURN_IF_ERROR(BuildSearch(spec, limits, plan.get()));
  }
  SPRUNG_RETURN_IF_ERROR(BuildValidation(spec, plan.get()));
  return plan;
}

absl::Status CheckNominalDesign(const StudyPlan& plan) {
  if (!plan.input) return absl::OkStatus();  // an identification study checks its own model
  SPRUNG_ASSIGN_OR_RETURN(auto prepared, sim::Prepare(*plan.input));
  const sim::CandidateResult nominal = prepared->Evaluate(sim::Candidate{"nominal", {}});
  if (nominal.status == sim::EvaluationStatus::kInvalid) {
    return FieldError("model", nominal.message);
  }
  return absl::OkStatus();
}

}  // namespace sprung::coordinator
