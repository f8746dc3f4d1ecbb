#include "coordinator/http/view/study_bundle.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "coordinator/analysis/analysis_json.h"
#include "coordinator/analysis/topsis.h"
#include "proto/json/study_json.h"

namespace sprung::view {

namespace {

nlohmann::json NumberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

const char* AlgorithmName(const v1::AlgorithmSpec& a) {
  switch (a.kind_case()) {
    case v1::AlgorithmSpec::kNsga2:
      return "nsga2";
    case v1::AlgorithmSpec::kMiga:
      return "miga";
    case v1::AlgorithmSpec::kWeighting:
      return "weighting";
    case v1::AlgorithmSpec::kDoe:
      return "doe";
    case v1::AlgorithmSpec::kSweep:
      return "sweep";
    case v1::AlgorithmSpec::kIdentification:
      return "identification";
    case v1::AlgorithmSpec::kBayesian:
      return "bayesian";
    default:
      return "";
  }
}

}  // namespace

nlohmann::json SpecSummaryToJson(const v1::StudySpec& spec) {
  nlohmann::json objectives = nlohmann::json::array();
  for (const auto& o : spec.objectives()) {
    objectives.push_back(
        {{"name", o.name()}, {"sense", o.sense() == v1::Objective::MAXIMIZE ? "max" : "min"}});
  }
  nlohmann::json variables = nlohmann::json::array();
  for (const auto& v : spec.variables()) {
    variables.push_back({{"name", v.name()}, {"lower", v.lower()}, {"upper", v.upper()}});
  }
  nlohmann::json constraints = nlohmann::json::array();
  for (const auto& c : spec.constraints()) {
    constraints.push_back({{"name", c.name()},
                           {"op", c.op() == v1::Constraint::LESS_EQUAL ? "<=" : ">="},
                           {"bound", c.bound()}});
  }
  return {{"objectives", objectives},
          {"variables", variables},
          {"constraints", constraints},
          {"algorithm", AlgorithmName(spec.algorithm())},
          {"seed", spec.seed()}};
}

v1::ProgressEvent ProgressFromStudy(const v1::Study& s) {
  v1::ProgressEvent e;
  e.set_study_id(s.id());
  e.set_state(s.state());
  e.set_generation(s.generation());
  e.set_evaluations_done(s.evaluations_done());
  e.set_evaluations_total(s.evaluations_total());
  e.set_evaluations_failed(s.evaluations_failed());
  e.set_message(s.message());
  return e;
}

ConvergenceAccumulator::ConvergenceAccumulator(const v1::StudySpec& spec) {
  for (const auto& o : spec.objectives()) maximise_.push_back(o.sense() == v1::Objective::MAXIMIZE);
}

void ConvergenceAccumulator::Add(const v1::StoredEvaluation& e) {
  Generation& g = generations_[e.generation()];
  g.best.resize(maximise_.size());
  if (e.status() != "ok") return;
  ++g.ok;
  for (size_t j = 0; j < maximise_.size() && j < static_cast<size_t>(e.objectives_size()); ++j) {
    const double v = e.objectives(static_cast<int>(j));
    if (!std::isfinite(v)) continue;
    if (!g.best[j] || (maximise_[j] ? v > *g.best[j] : v < *g.best[j])) g.best[j] = v;
  }
}

nlohmann::json ConvergenceAccumulator::ToJson(
    const std::map<int, double>& hypervolume_by_generation) const {
  // Generations arrive grouped per commit, but a resumed study may interleave: aggregate per
  // generation, then run the "best so far" over them in order.
  std::map<int, const Generation*> all;
  for (const auto& [g, data] : generations_) all[g] = &data;
  for (const auto& [g, hv] : hypervolume_by_generation) all.try_emplace(g, nullptr);
  std::vector<std::optional<double>> best(maximise_.size());
  int64_t ok_so_far = 0;
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [generation, data] : all) {
    if (data != nullptr) {
      ok_so_far += data->ok;
      for (size_t j = 0; j < best.size(); ++j) {
        const auto& b = data->best[j];
        if (b && (!best[j] || (maximise_[j] ? *b > *best[j] : *b < *best[j]))) best[j] = b;
      }
    }
    nlohmann::json best_json = nlohmann::json::array();
    for (const auto& b : best) best_json.push_back(b ? nlohmann::json(*b) : nlohmann::json());
    auto hv = hypervolume_by_generation.find(generation);
    out.push_back({{"generation", generation},
                   {"evaluations", ok_so_far},
                   {"best", best_json},
                   {"hypervolume", hv == hypervolume_by_generation.end()
                                       ? nlohmann::json()
                                       : NumberOrNull(hv->second)}});
  }
  return out;
}

std::vector<int> HypervolumeSampleGenerations(int last, int max_reads) {
  std::vector<int> out;
  if (last < 0) return out;
  int step = 1;
  while ((last / step) + 1 > std::max(1, max_reads - 1)) step *= 2;
  for (int g = 0; g < last; g += step) out.push_back(g);
  out.push_back(last);
  return out;
}

nlohmann::json TopsisOfFront(const v1::StudySpec& spec, const v1::ParetoFront& front) {
  if (front.points_size() < 2) {
    return {{"error", "TOPSIS needs at least two points on the front"}};
  }
  std::vector<analysis::TopsisCriterion> criteria;
  for (const auto& o : spec.objectives()) {
    analysis::TopsisCriterion c;
    c.name = o.name();
    c.sense = o.sense() == v1::Objective::MAXIMIZE ? analysis::CriterionSense::kBenefit
                                                   : analysis::CriterionSense::kCost;
    criteria.push_back(c);
  }
  analysis::Matrix matrix;
  std::vector<std::string> names;
  for (const auto& p : front.points()) {
    if (p.objectives_size() != static_cast<int>(criteria.size())) {
      return {{"error", "front points do not have one value per objective"}};
    }
    matrix.emplace_back(p.objectives().begin(), p.objectives().end());
    names.push_back(absl::StrCat("#", p.eval_id()));
  }
  analysis::TopsisOptions options;
  options.weighting = analysis::TopsisWeighting::kEqual;
  auto result = analysis::Topsis(matrix, criteria, options);
  if (!result.ok()) return {{"error", std::string(result.status().message())}};
  return analysis::TopsisToJson(*result, criteria, names, options.weighting);
}

namespace {

// Stored JSON text, parsed; kept as a string when it is not valid JSON.
nlohmann::json ParsedOrText(const std::string& text) {
  nlohmann::json v = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  return v.is_discarded() ? nlohmann::json(text) : v;
}

}  // namespace

nlohmann::json AnalysesToJson(const std::vector<std::pair<std::string, std::string>>& analyses) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [kind, text] : analyses) {
    out.push_back({{"kind", kind}, {"result", ParsedOrText(text)}});
  }
  return out;
}

nlohmann::json DecisionsToJson(const std::vector<StudyData::Decision>& decisions) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& d : decisions) {
    out.push_back({{"method", d.method},
                   {"spec", ParsedOrText(d.spec_json)},
                   {"ranking", ParsedOrText(d.ranking_json)}});
  }
  return out;
}

nlohmann::json StudyBundle(const StudyData& data) {
  nlohmann::json study = study_json::StudyToJson(data.study);
  study["spec"] = SpecSummaryToJson(data.study.spec());
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& e : data.newest_evaluations) rows.push_back(study_json::EvaluationToJson(e));
  return {{"study", study},
          {"progress", study_json::ProgressToJson(data.progress ? *data.progress
                                                          : ProgressFromStudy(data.study))},
          {"front", study_json::FrontToJson(data.front)},
          {"convergence", data.convergence},
          {"surrogate", data.surrogate},
          {"topsis", TopsisOfFront(data.study.spec(), data.front)},
          {"evaluations",
           {{"total", data.evaluations_total}, {"shown", rows.size()}, {"rows", rows}}},
          {"analyses", AnalysesToJson(data.analyses)},
          {"decisions", DecisionsToJson(data.decisions)}};
}

}  // namespace sprung::view
