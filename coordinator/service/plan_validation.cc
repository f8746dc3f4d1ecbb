// BuildValidation: the chosen designs checked on other scenarios at the end of a study
// (docs/references.md, 002).
#include <set>

#include "absl/strings/match.h"
#include "common/status_macros.h"
#include "coordinator/service/plan_common.h"
#include "coordinator/service/plan_decision.h"
#include "coordinator/service/plan_kinds.h"
#include "worker/service/convert.h"
#include "worker/sim/evaluate.h"

namespace sprung::coordinator {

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
                            BuildDecision(v.decision(), f + ".decision", NamesOf(*plan, spec)));
    def.decision = std::move(decision);
  } else if (v.has_decision()) {
    return FieldError(f + ".decision", "only with designs: TOPSIS");
  }
  plan->validation = std::move(def);
  return absl::OkStatus();
}

}  // namespace sprung::coordinator
