#include "cli/evaluation_output.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "cli/progress.h"
#include "worker/service/convert.h"
#include "worker/service/in_process.h"

namespace sprung::cli {
namespace {

std::string StatusName(v1::Evaluation::Status status) {
  return v1::Evaluation::Status_Name(status);
}

}  // namespace

absl::StatusOr<v1::EvaluateResponse> EvaluateHere(std::string_view verb,
                                                  const RequestFlags& flags,
                                                  const v1::EvaluateRequest& request) {
  // Counted in simulations, one per candidate and scenario, so that one candidate with many
  // scenarios shows progress too.
  Progress progress(std::string(verb), Progress::ModeFor(flags.quiet, flags.json), &std::cerr);
  const int64_t scenarios = std::max(1, request.scenarios_size());
  const int64_t total = request.candidates_size() * scenarios;
  return worker::EvaluateInProcess(request, {}, [&](int candidates, int scenarios_done) {
    const int current = std::min(candidates, request.candidates_size() - 1);
    progress.Update(absl::StrCat("candidate ", request.candidates(current).id()),
                    candidates * scenarios + scenarios_done, total, "runs");
  });
}

nlohmann::json EvaluationsToJson(const v1::EvaluateRequest& request,
                                 const v1::EvaluateResponse& response) {
  nlohmann::json evaluations = nlohmann::json::array();
  for (const v1::Evaluation& e : response.evaluations()) {
    // std::map: keys in a stable (sorted) order whatever the wire order was.
    const std::map<std::string, double> metrics(e.metrics().begin(), e.metrics().end());
    evaluations.push_back({{"candidate_id", e.candidate_id()},
                           {"status", StatusName(e.status())},
                           {"message", e.message()},
                           {"sim_seconds", e.sim_seconds()},
                           {"metrics", metrics}});
  }
  return {{"model", worker::ModelName(request.model())},
          {"worker", response.worker().empty() ? std::string("local") : response.worker()},
          {"evaluations", std::move(evaluations)}};
}

void PrintEvaluationTable(const v1::EvaluateResponse& response, std::ostream& out) {
  for (const v1::Evaluation& e : response.evaluations()) {
    out << absl::StrFormat("candidate %s: %s", e.candidate_id(), StatusName(e.status()));
    if (e.status() == v1::Evaluation::OK) {
      out << absl::StrFormat("  (%.3f s)", e.sim_seconds());
    } else {
      out << "  " << e.message();
    }
    out << "\n";
    const std::map<std::string, double> metrics(e.metrics().begin(), e.metrics().end());
    std::size_t width = 0;
    for (const auto& [name, value] : metrics) width = std::max(width, name.size());
    for (const auto& [name, value] : metrics) {
      out << absl::StrFormat("  %-*s  %.6g\n", static_cast<int>(width), name, value);
    }
  }
  if (!response.worker().empty()) out << "worker: " << response.worker() << "\n";
}

absl::Status WriteSeriesCsv(const v1::Evaluation& evaluation, const std::string& path) {
  if (evaluation.series_size() == 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("--output-csv: candidate '", evaluation.candidate_id(),
                     "' recorded no series (status ", StatusName(evaluation.status()), ")"));
  }
  const double rate = evaluation.series(0).sample_rate();
  std::size_t rows = 0;
  for (const v1::TimeSeries& s : evaluation.series()) {
    if (s.sample_rate() != rate) {
      return absl::InvalidArgumentError(
          "--output-csv: the recorded series have different sample rates; use --series to "
          "record one scenario");
    }
    rows = std::max(rows, static_cast<std::size_t>(s.values_size()));
  }
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary);
    if (!out) return absl::PermissionDeniedError(absl::StrCat(path, ": cannot write"));
    // Columns are named by output alone unless the series span several scenarios.
    bool one_scenario = true;
    for (const v1::TimeSeries& s : evaluation.series()) {
      one_scenario = one_scenario && s.scenario() == evaluation.series(0).scenario();
    }
    out << "time";
    for (const v1::TimeSeries& s : evaluation.series()) {
      out << "," << (one_scenario ? s.output() : s.scenario() + "/" + s.output());
    }
    out << "\n";
    for (std::size_t k = 0; k < rows; ++k) {
      // %.17g round-trips a double; the CSV is data for plots and residuals, not for reading.
      out << absl::StrFormat("%.17g", static_cast<double>(k) / rate);
      for (const v1::TimeSeries& s : evaluation.series()) {
        out << ",";
        if (k < static_cast<std::size_t>(s.values_size())) {
          out << absl::StrFormat("%.17g", s.values(static_cast<int>(k)));
        }
      }
      out << "\n";
    }
    if (!out.flush()) return absl::DataLossError(absl::StrCat(path, ": write failed"));
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) return absl::PermissionDeniedError(absl::StrCat(path, ": ", error.message()));
  return absl::OkStatus();
}

int ReportEvaluations(std::string_view verb, const RequestFlags& flags,
                      const v1::EvaluateRequest& request, const v1::EvaluateResponse& response) {
  if (flags.json) {
    std::cout << EvaluationsToJson(request, response).dump(2) << "\n";
  } else {
    PrintEvaluationTable(response, std::cout);
  }
  int code = kExitOk;
  for (const v1::Evaluation& e : response.evaluations()) {
    if (e.status() != v1::Evaluation::OK) {
      std::cerr << "sprung " << verb << ": candidate " << e.candidate_id() << " "
                << StatusName(e.status()) << ": " << e.message() << "\n";
      code = kExitFailure;
    }
  }
  if (!flags.output_csv.empty() && response.evaluations_size() > 0) {
    if (absl::Status s = WriteSeriesCsv(response.evaluations(0), flags.output_csv); !s.ok()) {
      return Fail(verb, s, kExitFailure);
    }
  }
  return code;
}

}  // namespace sprung::cli
