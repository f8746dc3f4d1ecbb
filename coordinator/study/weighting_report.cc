// The "weighting" analysis: Kaldas et al.'s table of optima (docs/references.md, 000), one row per
// weight vector.
#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "coordinator/study/study_reports.h"
#include "worker/sim/analysis/dynamic_stiffness.h"
#include "worker/sim/models/compiled_model.h"

namespace sprung::coordinator {
namespace {

// The top mount's roles (series_damper_mount) that the model exposes as parameters.
constexpr const char* kMountRoles[] = {"ke1", "ke2", "ke3", "ffr_max", "x_fr", "kd", "cd", "fd"};

// |K*| in N/mm and the loss angle in degrees of the mount alone (a damper of 1e6 N s/m in
// series is rigid beside it), at the design's parameter values.
absl::StatusOr<nlohmann::json> MountCurve(const WeightingDef& w, const sim::CompiledModel& model,
                                         const std::map<std::string, double>& design) {
  SPRUNG_ASSIGN_OR_RETURN(std::vector<double> values, model.Resolve(design));
  sim::ElementSpec mount{"series_damper_mount", "mount", {{"c", 1e6}}};
  for (size_t i = 0; i < model.parameters().size(); ++i) {
    for (const char* role : kMountRoles) {
      if (model.parameters()[i].name == role) mount.parameters[role] = values[i];
    }
  }
  SPRUNG_ASSIGN_OR_RETURN(auto points, sim::DynamicStiffness(mount, w.stiffness_amplitude,
                                                             w.stiffness_frequencies_hz));
  nlohmann::json curve = nlohmann::json::array();
  for (const auto& p : points) {
    curve.push_back({{"frequency_hz", p.frequency_hz},
                     {"magnitude_n_per_mm", p.magnitude / 1000.0},
                     {"loss_angle_deg", p.loss_angle * 180.0 / M_PI}});
  }
  return curve;
}

}  // namespace

absl::StatusOr<nlohmann::json> WeightingReport(const FinishContext& context,
                                               const StoredResults& results) {
  const StudyPlan& plan = *context.plan;
  const WeightingDef& w = *plan.weighting();
  const int64_t k_count = static_cast<int64_t>(w.weights.size());

  SPRUNG_ASSIGN_OR_RETURN(auto nominal_out,
                          EvaluateExtra(context, plan.input, {sim::Candidate{"nominal", {}}}));
  const sim::CandidateResult& nominal = nominal_out[0].result;
  if (nominal.status != sim::EvaluationStatus::kOk) {
    return absl::FailedPreconditionError(absl::StrCat("the nominal design: ", nominal.message));
  }
  std::unique_ptr<sim::CompiledModel> model;
  if (!w.stiffness_frequencies_hz.empty()) {
    SPRUNG_ASSIGN_OR_RETURN(model, sim::CompiledModel::Compile(plan.input->model));
  }

  nlohmann::json objectives = nlohmann::json::array();
  for (const auto& o : plan.objectives) objectives.push_back(o.name);
  nlohmann::json out = {{"objectives", objectives}, {"nominal", {{"metrics", nominal.metrics}}}};
  if (model) {
    SPRUNG_ASSIGN_OR_RETURN(out["nominal"]["dynamic_stiffness"], MountCurve(w, *model, {}));
    out["stiffness_amplitude_m"] = w.stiffness_amplitude;
  }

  std::map<int64_t, const storage::EvaluationRecord*> best;  // by weight vector
  for (const auto& e : results.front) best[e.eval_id % k_count] = &e;
  nlohmann::json rows = nlohmann::json::array();
  for (int64_t k = 0; k < k_count; ++k) {
    nlohmann::json row = {{"name", w.names[k]}, {"weights", w.weights[k]}};
    auto it = best.find(k);
    if (it == best.end()) {
      row["eval_id"] = nullptr;  // no successful evaluation for this vector
      rows.push_back(row);
      continue;
    }
    const storage::EvaluationRecord& e = *it->second;
    nlohmann::json raw = nlohmann::json::object(), normalised = nlohmann::json::object();
    double fitness = 0;
    for (size_t i = 0; i < plan.objectives.size() && i < e.objectives.size(); ++i) {
      raw[plan.objectives[i].name] = e.objectives[i];
      const double q = context.scaling.ToAlgorithm(i, e.objectives[i]);
      normalised[plan.objectives[i].name] = q;
      fitness += w.weights[k][i] * q;
    }
    row["eval_id"] = e.eval_id;
    row["params"] = e.params;
    row["objectives"] = raw;
    row["normalised"] = normalised;
    row["fitness"] = fitness;
    row["metrics"] = e.metrics;
    if (model) {
      SPRUNG_ASSIGN_OR_RETURN(row["dynamic_stiffness"], MountCurve(w, *model, e.params));
    }
    rows.push_back(row);
  }
  out["rows"] = rows;
  return out;
}

}  // namespace sprung::coordinator
