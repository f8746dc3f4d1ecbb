#include "coordinator/service/plan_decision.h"

#include "common/status_macros.h"
#include "coordinator/service/plan_common.h"
#include "google/protobuf/util/json_util.h"
#include "worker/service/convert.h"

namespace sprung::coordinator {
namespace {

std::optional<std::vector<std::string>> SweepAxes(const v1::StudySpec& spec) {
  if (!spec.algorithm().has_sweep()) return std::nullopt;
  std::vector<std::string> axes;
  for (const auto& a : spec.algorithm().sweep().axes()) axes.push_back(a.parameter());
  return axes;
}

}  // namespace

PlanNames NamesOf(const v1::StudySpec& spec) {
  PlanNames names;
  for (const auto& o : spec.objectives()) names.criteria.insert(o.name());
  for (const auto& c : spec.constraints()) names.criteria.insert(c.name());
  for (const auto& m : spec.metrics()) names.criteria.insert(MetricName(worker::ToSim(m)));
  if (spec.algorithm().has_sweep()) {
    // A sweep's variables are its axes' and held parameters (BuildSweep).
    for (const auto& a : spec.algorithm().sweep().axes()) {
      names.criteria.insert(a.parameter());
      for (const auto& [name, value] : a.hold()) names.criteria.insert(name);
    }
  } else {
    for (const auto& v : spec.variables()) names.criteria.insert(v.name());
  }
  names.sweep_axes = SweepAxes(spec);
  return names;
}

PlanNames NamesOf(const StudyPlan& plan, const v1::StudySpec& spec) {
  PlanNames names;
  if (plan.input) {
    for (const auto& m : plan.input->metrics) names.criteria.insert(m.name);
  }
  for (const auto& v : plan.problem.variables) names.criteria.insert(v.name);
  names.sweep_axes = SweepAxes(spec);
  return names;
}

absl::StatusOr<DecisionDef> BuildDecision(const v1::DecisionSpec& d, const std::string& field,
                                          const PlanNames& names) {
  DecisionDef def;
  if (d.criteria_size() == 0) return FieldError(field + ".criteria", "at least one criterion");
  const std::set<std::string>& known = names.criteria;
  std::set<std::string> seen;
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
    if (!names.sweep_axes) {
      return FieldError(field + ".sweep_parameter", "only for sweep studies");
    }
    for (size_t a = 0; a < names.sweep_axes->size(); ++a) {
      if ((*names.sweep_axes)[a] == d.sweep_parameter()) {
        def.sweep_axis = static_cast<int>(a);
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

}  // namespace sprung::coordinator
