#include "cli/request_flags.h"

#include <cmath>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "cli/client/proto_file.h"
#include "common/status_macros.h"
#include "worker/service/convert.h"
#include "worker/sim/models/compiled_model.h"

namespace sprung::cli {
namespace {

const sim::ModelInfo* FindModel(const sim::Catalogue& catalogue, const std::string& name) {
  for (const sim::ModelInfo& model : catalogue.models) {
    if (model.name == name) return &model;
  }
  return nullptr;
}

// A document is a whole EvaluateRequest when it has a key only EvaluateRequest has; any other
// document is read as a Scenario (whose parser then names unknown keys).
bool IsWholeRequest(const nlohmann::json& json) {
  if (!json.is_object()) return false;
  for (const char* key : {"model", "scenarios", "metrics", "series", "candidates"}) {
    if (json.contains(key)) return true;
  }
  return false;
}

absl::Status ReadScenarioFile(const std::string& path, v1::EvaluateRequest* request) {
  SPRUNG_ASSIGN_OR_RETURN(nlohmann::json json, ReadYamlOrJsonFile(path));
  if (IsWholeRequest(json)) return JsonToMessage(json, path, request);
  v1::Scenario scenario;
  if (absl::Status s = JsonToMessage(json, path, &scenario); !s.ok()) return s;
  *request->add_scenarios() = std::move(scenario);
  return absl::OkStatus();
}

absl::StatusOr<v1::Scenario> ScenarioFromFlags(const RequestFlags& flags) {
  v1::Scenario scenario;
  scenario.set_name(flags.excitation);
  scenario.set_duration(flags.duration);
  scenario.set_sample_rate(flags.rate);
  scenario.set_speed(flags.speed);
  v1::Excitation* excitation = scenario.mutable_excitation();
  excitation->set_type(flags.excitation);
  excitation->set_road_class(flags.road_class);
  for (const std::string& param : flags.params) {
    SPRUNG_ASSIGN_OR_RETURN(auto kv, ParseAssignment("--param", param));
    (*excitation->mutable_parameters())[kv.first] = kv.second;
  }
  return scenario;
}

// Metrics named by the default "<scenario>/<output>/<kind>" are filled in by the sim.
void AddDefaultMetrics(const sim::ModelInfo& model, v1::EvaluateRequest* request) {
  const char* kind = model.dynamic ? "rms" : "value";
  std::vector<std::string> scenarios;
  if (model.dynamic && request->scenarios_size() > 1) {
    for (const v1::Scenario& s : request->scenarios()) scenarios.push_back(s.name());
  } else {
    scenarios.push_back("");  // the only scenario, or the static model
  }
  for (const std::string& scenario : scenarios) {
    for (const sim::OutputInfo& output : model.outputs) {
      v1::Metric* metric = request->add_metrics();
      metric->set_scenario(scenario);
      metric->set_output(output.name);
      metric->set_kind(kind);
    }
  }
}

absl::Status AddSeries(const RequestFlags& flags, const sim::ModelInfo* model,
                       v1::EvaluateRequest* request) {
  for (const std::string& text : flags.series) {
    v1::SeriesRequest* series = request->add_series();
    const std::size_t slash = text.rfind('/');
    if (slash == std::string::npos) {
      series->set_output(text);
    } else {
      series->set_scenario(text.substr(0, slash));
      series->set_output(text.substr(slash + 1));
    }
    if (series->output().empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat("--series '", text, "': expected [SCENARIO/]OUTPUT"));
    }
  }
  if (flags.output_csv.empty() || request->series_size() > 0 || model == nullptr) {
    return absl::OkStatus();
  }
  if (!model->dynamic) {
    return absl::InvalidArgumentError(
        absl::StrCat("--output-csv: model '", model->name, "' is static and has no time series"));
  }
  // Every output of the first scenario: one CSV has one time base.
  const std::string scenario =
      request->scenarios_size() > 1 ? request->scenarios(0).name() : std::string();
  for (const sim::OutputInfo& output : model->outputs) {
    v1::SeriesRequest* series = request->add_series();
    series->set_scenario(scenario);
    series->set_output(output.name);
  }
  return absl::OkStatus();
}

}  // namespace

void AddRequestFlags(CLI::App* command, RequestFlags* flags) {
  command->add_option("--model", flags->model,
                      "model topology (see `sprung models`), or a model definition file "
                      "(.yaml, .json; docs/models.md)");
  command->add_option("--set", flags->sets, "parameter override NAME=VALUE (repeatable)")
      ->allow_extra_args(false);
  CLI::Option* file =
      command->add_option("--scenario", flags->scenario_file,
                          "YAML/JSON Scenario or whole EvaluateRequest (protobuf JSON mapping)");
  std::vector<CLI::Option*> scenario_flags = {
      command->add_option("--excitation", flags->excitation,
                          "excitation type: step, bump, sine, iso8608, ..."),
      command->add_option("--param", flags->params, "excitation parameter KEY=VALUE (repeatable)")
          ->allow_extra_args(false),
      command->add_option("--road-class", flags->road_class, "ISO 8608 road class A..H"),
      command->add_option("--duration", flags->duration, "simulated time in s (default 10)"),
      command->add_option("--rate", flags->rate, "output sample rate in Hz (default 1000)"),
      command->add_option("--speed", flags->speed, "vehicle speed in m/s (default 20)"),
  };
  for (CLI::Option* option : scenario_flags) option->excludes(file);
  command
      ->add_option("--metric", flags->metrics,
                   "OUTPUT:KIND[:WEIGHTING] or OUTPUT:KIND:F_LOW:F_HIGH (repeatable; default "
                   "rms of every output, value of a static model's)")
      ->allow_extra_args(false);
  command
      ->add_option("--series", flags->series,
                   "[SCENARIO/]OUTPUT to record for --output-csv (default: every output)")
      ->allow_extra_args(false);
  command->add_option("--output-csv", flags->output_csv,
                      "write the recorded time series of the first candidate to FILE");
  command->add_flag("--json", flags->json, "print JSON (stable keys) instead of a table");
}

absl::StatusOr<std::pair<std::string, double>> ParseAssignment(const std::string& flag,
                                                               const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    return absl::InvalidArgumentError(absl::StrCat(flag, " '", text, "': expected NAME=VALUE"));
  }
  const std::string name(text.substr(0, eq));
  const std::string value_text = text.substr(eq + 1);
  double value = 0.0;
  if (!absl::SimpleAtod(value_text, &value) || !std::isfinite(value)) {
    return absl::InvalidArgumentError(
        absl::StrCat(flag, " ", name, ": '", value_text, "' is not a finite number"));
  }
  return std::make_pair(name, value);
}

absl::StatusOr<v1::Metric> ParseMetricFlag(const std::string& text) {
  const std::vector<std::string> parts = absl::StrSplit(text, ':');
  if (parts.size() < 2 || parts.size() > 4 || parts[0].empty() || parts[1].empty()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--metric '", text,
        "': expected OUTPUT:KIND, OUTPUT:KIND:WEIGHTING or OUTPUT:KIND:F_LOW:F_HIGH"));
  }
  v1::Metric metric;
  metric.set_output(parts[0]);
  metric.set_kind(parts[1]);
  if (parts.size() == 3) {
    // ISO 2631-1 kinds take a weighting: body_acc:weighted_rms:Wk. The sim checks the name,
    // in any case; the metric's name spells it in lower case, so Wk and wk name one metric.
    metric.set_weighting(parts[2]);
    metric.set_name(absl::StrCat(parts[0], "/", parts[1], "_", absl::AsciiStrToLower(parts[2])));
    return metric;
  }
  if (parts.size() == 4) {
    double f_low = 0.0, f_high = 0.0;
    if (!absl::SimpleAtod(parts[2], &f_low) || !absl::SimpleAtod(parts[3], &f_high)) {
      return absl::InvalidArgumentError(
          absl::StrCat("--metric '", text, "': F_LOW and F_HIGH must be numbers in Hz"));
    }
    metric.set_f_low(f_low);
    metric.set_f_high(f_high);
    // The sim's default name "<scenario>/<output>/<kind>" would repeat for several bands of
    // one output, so a band gets its own name.
    metric.set_name(absl::StrCat(parts[0], "/", parts[1], "_", parts[2], "_", parts[3]));
  }
  return metric;
}

absl::Status SetModelFlag(const std::string& value, v1::ModelSpec* model) {
  if (!absl::EndsWith(value, ".yaml") && !absl::EndsWith(value, ".yml") &&
      !absl::EndsWith(value, ".json")) {
    model->set_topology(value);
    return absl::OkStatus();
  }
  return ReadMessageFile(value, model->mutable_definition());
}

absl::StatusOr<const sim::ModelInfo*> FindModelInfo(const v1::ModelSpec& model,
                                                    const sim::Catalogue& catalogue,
                                                    sim::ModelInfo* storage) {
  if (!model.has_definition()) return FindModel(catalogue, model.topology());
  SPRUNG_ASSIGN_OR_RETURN(std::unique_ptr<sim::CompiledModel> compiled,
                          sim::CompiledModel::Compile(worker::ToSim(model)));
  *storage = compiled->info();
  return storage;
}

absl::StatusOr<v1::EvaluateRequest> BuildRequest(const RequestFlags& flags,
                                                 const sim::Catalogue& catalogue) {
  v1::EvaluateRequest request;
  if (!flags.scenario_file.empty()) {
    if (absl::Status s = ReadScenarioFile(flags.scenario_file, &request); !s.ok()) return s;
  }
  if (!flags.model.empty()) {
    if (absl::Status s = SetModelFlag(flags.model, request.mutable_model()); !s.ok()) return s;
  }
  if (request.model().topology().empty() && !request.model().has_definition()) {
    return absl::InvalidArgumentError(
        "--model: required (see `sprung models` for the names, or give a definition file)");
  }
  sim::ModelInfo defined;
  SPRUNG_ASSIGN_OR_RETURN(const sim::ModelInfo* found,
                          FindModelInfo(request.model(), catalogue, &defined));
  const sim::ModelInfo* model = found;

  if (flags.scenario_file.empty()) {
    if (!flags.excitation.empty()) {
      SPRUNG_ASSIGN_OR_RETURN(v1::Scenario scenario, ScenarioFromFlags(flags));
      *request.add_scenarios() = std::move(scenario);
    } else if (model != nullptr && model->dynamic) {
      return absl::InvalidArgumentError(
          absl::StrCat("--excitation: required for the dynamic model '", model->name,
                       "' (or give --scenario FILE)"));
    }
  }

  for (const std::string& text : flags.metrics) {
    SPRUNG_ASSIGN_OR_RETURN(v1::Metric metric, ParseMetricFlag(text));
    // Band names follow the sim's "<scenario>/<output>/..." pattern when there is one scenario.
    if (!metric.name().empty() && request.scenarios_size() == 1) {
      metric.set_name(absl::StrCat(request.scenarios(0).name(), "/", metric.name()));
    }
    *request.add_metrics() = std::move(metric);
  }
  if (request.metrics_size() == 0 && model != nullptr) AddDefaultMetrics(*model, &request);
  if (absl::Status s = AddSeries(flags, model, &request); !s.ok()) return s;

  if (request.candidates_size() == 0) request.add_candidates()->set_id("cli");
  for (int i = 0; i < request.candidates_size(); ++i) {
    v1::Candidate* candidate = request.mutable_candidates(i);
    if (candidate->id().empty()) candidate->set_id(absl::StrCat("c", i));
  }
  for (const std::string& text : flags.sets) {
    SPRUNG_ASSIGN_OR_RETURN(auto kv, ParseAssignment("--set", text));
    for (v1::Candidate& candidate : *request.mutable_candidates()) {
      (*candidate.mutable_parameters())[kv.first] = kv.second;
    }
  }
  return request;
}

int ExitCodeForBuildError(const absl::Status& status) {
  return absl::IsInvalidArgument(status) ? kExitUsage : kExitFailure;
}

}  // namespace sprung::cli
