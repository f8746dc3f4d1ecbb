// sprung decide: a TOPSIS decision on a study's front or evaluations, run and stored by the
// coordinator (Decide). sprung results: the analyses and decisions stored with a study.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_format.h"
#include "cli/client/studies_client.h"
#include "cli/study_results_output.h"
#include "cli/topsis_flags.h"
#include "cli/verbs.h"
#include "common/status_macros.h"

namespace sprung::cli {
namespace {

struct DecideFlags {
  std::string coordinator;
  std::string id;
  bool topsis = false;
  std::vector<std::string> criteria;
  std::string weights;
  std::string source = "front";
  std::string axis;
  bool json = false;
};

absl::StatusOr<v1::DecisionSpec> BuildSpec(const DecideFlags& f) {
  if (!f.topsis) return absl::InvalidArgumentError("--topsis: the only method; give it");
  if (f.criteria.empty()) return absl::InvalidArgumentError("--criteria: at least one");
  std::vector<analysis::TopsisCriterion> criteria;
  bool weighted = false;
  v1::DecisionSpec spec;
  for (const auto& text : f.criteria) {
    SPRUNG_ASSIGN_OR_RETURN(auto c, ParseCriterion(text, &weighted));
    v1::Criterion* out = spec.add_criteria();
    out->set_name(c.name);
    out->set_sense(c.sense == analysis::CriterionSense::kBenefit ? v1::Criterion::BENEFIT
                                                                 : v1::Criterion::COST);
    if (text.find(':') != text.rfind(':')) out->set_weight(c.weight);
    criteria.push_back(c);
  }
  SPRUNG_ASSIGN_OR_RETURN(auto weights, ParseWeightsFlag(f.weights, weighted));
  switch (weights.weighting) {
    case analysis::TopsisWeighting::kGiven: spec.set_weighting(v1::DecisionSpec::GIVEN); break;
    case analysis::TopsisWeighting::kEntropy: spec.set_weighting(v1::DecisionSpec::ENTROPY); break;
    case analysis::TopsisWeighting::kAhp: spec.set_weighting(v1::DecisionSpec::AHP); break;
    case analysis::TopsisWeighting::kEqual: spec.set_weighting(v1::DecisionSpec::EQUAL); break;
  }
  if (!weights.ahp_path.empty()) {
    SPRUNG_ASSIGN_OR_RETURN(auto pairwise, LoadPairwise(weights.ahp_path, criteria));
    for (const auto& row : pairwise) {
      for (double v : row) spec.add_ahp_pairwise(v);
    }
  }
  if (f.source == "evaluations") {
    spec.set_source(v1::DecisionSpec::EVALUATIONS);
  } else if (f.source != "front") {
    return absl::InvalidArgumentError("--source " + f.source + ": expected front or evaluations");
  }
  if (!f.axis.empty()) {
    spec.set_sweep_parameter(f.axis);
    spec.set_source(v1::DecisionSpec::EVALUATIONS);
  }
  return spec;
}

int RunDecide(const DecideFlags& f) {
  auto spec = BuildSpec(f);
  if (!spec.ok()) {
    return Fail("decide", spec.status(),
                absl::IsInvalidArgument(spec.status()) ? kExitUsage : kExitFailure);
  }
  StudiesClient client(f.coordinator);
  auto decision = client.Decide(f.id, *spec);
  if (!decision.ok()) {
    return Fail("decide", decision.status(),
                absl::IsInvalidArgument(decision.status()) ? kExitUsage : kExitFailure);
  }
  for (const auto& w : decision->warnings()) std::cerr << "sprung decide: warning: " << w << "\n";
  if (f.json) {
    nlohmann::json out = nlohmann::json::parse(decision->json());
    out["study_id"] = decision->study_id();
    out["method"] = decision->method();
    std::cout << out.dump(2) << std::endl;
  } else {
    PrintDecision(*decision, std::cout);
  }
  return kExitOk;
}

int RunResults(const DecideFlags& f) {
  StudiesClient client(f.coordinator);
  auto results = client.Results(f.id);
  if (!results.ok()) return Fail("results", results.status(), kExitFailure);
  if (f.json) {
    std::cout << ResultsToJson(*results).dump(2) << std::endl;
  } else {
    PrintResults(*results, std::cout);
  }
  return kExitOk;
}

void AddCommon(CLI::App* cmd, DecideFlags& f) {
  cmd->add_option("id", f.id, "study id")->required();
  f.coordinator = EnvOr("SPRUNG_COORDINATOR", "127.0.0.1:7070");
  cmd->add_option("--coordinator", f.coordinator,
                  "coordinator HOST:PORT (env SPRUNG_COORDINATOR; default 127.0.0.1:7070)");
  cmd->add_flag("--json", f.json, "machine-readable output");
}

}  // namespace

Verb AddDecideVerb(CLI::App& app) {
  auto f = std::make_shared<DecideFlags>();
  CLI::App* cmd = app.add_subcommand("decide", "pick a design of a study by TOPSIS (stored)");
  AddCommon(cmd, *f);
  cmd->add_flag("--topsis", f->topsis, "rank by TOPSIS (Hwang and Yoon)");
  cmd->add_option("--criteria", f->criteria,
                  "name:cost|benefit[:weight]: an objective, constraint, metric or parameter")
      ->take_all();
  cmd->add_option("--weights", f->weights, "equal | given | entropy | ahp:FILE");
  cmd->add_option("--source", f->source, "front (default) or evaluations");
  cmd->add_option("--axis", f->axis, "sweep studies: only the rows sweeping this parameter");
  return {cmd, [f] { return RunDecide(*f); }};
}

Verb AddResultsVerb(CLI::App& app) {
  auto f = std::make_shared<DecideFlags>();
  CLI::App* cmd = app.add_subcommand("results", "a study's stored analyses and decisions");
  AddCommon(cmd, *f);
  return {cmd, [f] { return RunResults(*f); }};
}

}  // namespace sprung::cli
