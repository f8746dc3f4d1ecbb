// sprung sweep: one-at-a-time sweeps around the nominal design (coordinator/analysis/sweep.h),
// evaluated in this process through the simulate path. The scenario and --set flags are the
// simulate ones; --set gives the nominal design. The CSV output (one row per candidate, one
// column per metric) is a decision matrix `sprung topsis` reads directly.
#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "cli/evaluation_output.h"
#include "cli/request_flags.h"
#include "cli/verbs.h"
#include "common/status_macros.h"
#include "coordinator/analysis/sweep.h"
#include "nlohmann/json.hpp"
#include "worker/service/convert.h"
#include "worker/sim/catalogue.h"

namespace sprung::cli {
namespace {

constexpr const char* kVerb = "sweep";

struct SweepFlags {
  RequestFlags request;
  std::vector<std::string> vary;  // "name:start:stop:step|nCOUNT[,other=value...]"
  bool csv = false;
};

// "ks:10000:200000:10000,cs=1000" sweeps ks by steps of 10,000 with cs held at 1,000;
// "ks:1e4:2e5:n20" asks for 20 evenly spaced points instead of a step.
absl::StatusOr<analysis::SweepAxis> ParseVary(const std::string& text) {
  const std::vector<std::string> pieces = absl::StrSplit(text, ',');
  const std::vector<std::string> parts = absl::StrSplit(pieces[0], ':');
  const auto bad = [&] {
    return absl::InvalidArgumentError(absl::StrCat(
        "--vary ", text, ": expected name:start:stop:step (or :nCOUNT)[,other=value...]"));
  };
  analysis::SweepAxis axis;
  if (parts.size() != 4 || parts[0].empty()) return bad();
  axis.parameter = parts[0];
  if (!absl::SimpleAtod(parts[1], &axis.start) || !absl::SimpleAtod(parts[2], &axis.stop)) {
    return bad();
  }
  if (!parts[3].empty() && parts[3][0] == 'n') {
    int count = 0;
    if (!absl::SimpleAtoi(parts[3].substr(1), &count)) return bad();
    axis.count = count;
  } else {
    double step = 0;
    if (!absl::SimpleAtod(parts[3], &step)) return bad();
    axis.step = step;
  }
  for (std::size_t i = 1; i < pieces.size(); ++i) {
    SPRUNG_ASSIGN_OR_RETURN(auto hold, ParseAssignment("--vary", pieces[i]));
    axis.hold.push_back(hold);
  }
  return axis;
}

int RunSweep(const SweepFlags& flags) {
  if (!flags.request.output_csv.empty()) {
    return Fail(kVerb, absl::InvalidArgumentError("--output-csv: not supported by sweep"),
                kExitUsage);
  }
  analysis::SweepPlanOptions plan;
  for (const std::string& text : flags.vary) {
    absl::StatusOr<analysis::SweepAxis> axis = ParseVary(text);
    if (!axis.ok()) return Fail(kVerb, axis.status(), kExitUsage);
    plan.axes.push_back(*axis);
  }
  absl::StatusOr<v1::EvaluateRequest> request = BuildRequest(flags.request, sim::GetCatalogue());
  if (!request.ok()) return Fail(kVerb, request.status(), ExitCodeForBuildError(request.status()));
  if (request->candidates_size() != 1) {
    return Fail(kVerb,
                absl::InvalidArgumentError("--scenario: a sweep needs one nominal candidate"),
                kExitUsage);
  }
  // Sorted so the plan (and the candidates' ids) do not depend on protobuf map order.
  std::map<std::string, double> nominal(request->candidates(0).parameters().begin(),
                                        request->candidates(0).parameters().end());
  plan.nominal.assign(nominal.begin(), nominal.end());
  absl::StatusOr<std::vector<analysis::SweepCandidate>> candidates = analysis::PlanSweeps(plan);
  if (!candidates.ok()) return Fail(kVerb, candidates.status(), kExitUsage);

  request->clear_candidates();
  for (const analysis::SweepCandidate& c : *candidates) {
    v1::Candidate* candidate = request->add_candidates();
    candidate->set_id(c.id);
    for (const auto& [name, value] : c.parameters) (*candidate->mutable_parameters())[name] = value;
  }
  absl::StatusOr<v1::EvaluateResponse> response = EvaluateHere(kVerb, flags.request, *request);
  if (!response.ok()) return Fail(kVerb, response.status(), kExitFailure);

  std::set<std::string> metric_set;
  for (const v1::Evaluation& e : response->evaluations()) {
    for (const auto& [name, value] : e.metrics()) metric_set.insert(name);
  }
  const std::vector<std::string> metrics(metric_set.begin(), metric_set.end());
  int code = kExitOk;
  nlohmann::json json_candidates = nlohmann::json::array();
  if (!flags.request.json) {
    std::cout << (flags.csv
                      ? "candidate,parameter,value"
                      : absl::StrFormat("%-20s %-10s %14s", "candidate", "parameter", "value"));
    for (const std::string& m : metrics) {
      std::cout << (flags.csv ? absl::StrCat(",", m) : absl::StrFormat(" %14s", m));
    }
    std::cout << "\n";
  }
  for (int i = 0; i < response->evaluations_size(); ++i) {
    const v1::Evaluation& e = response->evaluations(i);
    const analysis::SweepCandidate& c = (*candidates)[i];
    if (e.status() != v1::Evaluation::OK) {
      std::cerr << "sprung sweep: candidate " << c.id << " failed: " << e.message() << "\n";
      code = kExitFailure;
    }
    if (flags.request.json) {
      nlohmann::json values = nlohmann::json::object();
      for (const std::string& m : metrics) {
        auto it = e.metrics().find(m);
        values[m] = it == e.metrics().end() ? nlohmann::json(nullptr) : nlohmann::json(it->second);
      }
      json_candidates.push_back({{"id", c.id},
                                 {"parameter", c.parameter},
                                 {"value", c.value},
                                 {"parameters", c.parameters},
                                 {"status", v1::Evaluation::Status_Name(e.status())},
                                 {"message", e.message()},
                                 {"metrics", values}});
      continue;
    }
    std::cout << (flags.csv ? absl::StrFormat("%s,%s,%.10g", c.id, c.parameter, c.value)
                            : absl::StrFormat("%-20s %-10s %14.6g", c.id, c.parameter, c.value));
    for (const std::string& m : metrics) {
      auto it = e.metrics().find(m);
      const std::string cell = it == e.metrics().end() ? "" : absl::StrFormat("%.10g", it->second);
      std::cout << (flags.csv ? absl::StrCat(",", cell) : absl::StrFormat(" %14s", cell));
    }
    std::cout << "\n";
  }
  if (flags.request.json) {
    nlohmann::json out = {{"model", worker::ModelName(request->model())},
                          {"metrics", metrics},
                          {"candidates", json_candidates}};
    std::cout << out.dump(2) << "\n";
  }
  return code;
}

}  // namespace

Verb AddSweepVerb(CLI::App& app) {
  auto flags = std::make_shared<SweepFlags>();
  CLI::App* command = app.add_subcommand(
      "sweep", "one-at-a-time parameter sweeps around the --set design, in this process");
  AddRequestFlags(command, &flags->request);
  command
      ->add_option("--vary", flags->vary,
                   "name:start:stop:step (or :nCOUNT)[,other=value...] per swept parameter")
      ->required();
  command->add_flag("--csv", flags->csv, "print CSV (a decision matrix for `sprung topsis`)");
  command->add_flag("--quiet", flags->request.quiet, "no progress on stderr");
  return {command, [flags] { return RunSweep(*flags); }};
}

}  // namespace sprung::cli
