// The flags shared by `simulate` and `evaluate`, and how they become one EvaluateRequest.
//
// A request comes from --scenario FILE (a Scenario, or a whole EvaluateRequest when the
// document has any of the keys model, scenarios, metrics, series, candidates) or from the
// scenario flags (--excitation, --param, --road-class, --duration, --rate, --speed), never
// both. --model, --set and --metric then apply on top: --model names the topology, every
// --set overrides a parameter of every candidate (one candidate "cli" when the file has
// none), --metric adds metrics. With no metric at all, every output of the model gets "rms"
// (dynamic models) or "value" (static ones) under every scenario.
#ifndef SPRUNG_CLI_REQUEST_FLAGS_H_
#define SPRUNG_CLI_REQUEST_FLAGS_H_

#include <string>
#include <utility>
#include <vector>

#include "CLI/CLI.hpp"
#include "absl/status/statusor.h"
#include "cli/verb.h"
#include "sprung/v1/simulator.pb.h"
#include "worker/sim/catalogue.h"

namespace sprung::cli {

struct RequestFlags {
  std::string model;
  std::vector<std::string> sets;  // "name=value"
  std::string scenario_file;
  std::string excitation;
  std::vector<std::string> params;  // "key=value" of the excitation
  std::string road_class;
  double duration = 10.0;            // s
  double rate = 1000.0;              // Hz
  double speed = 20.0;               // m/s (72 km/h)
  std::vector<std::string> metrics;  // "output:kind[:weighting]" or "output:kind:f_low:f_high"
  std::vector<std::string> series;   // "[scenario/]output" to record
  std::string output_csv;
  bool json = false;
  bool quiet = false;  // no progress on stderr (in-process verbs)
};

// Adds the flags above to `command`; `flags` must outlive the parse.
void AddRequestFlags(CLI::App* command, RequestFlags* flags);

// "name=value" -> {name, value}. INVALID_ARGUMENT naming `flag` and the text when the name is
// empty or the value is not a finite number.
absl::StatusOr<std::pair<std::string, double>> ParseAssignment(const std::string& flag,
                                                               const std::string& text);

// "output:kind[:f_low:f_high]" -> Metric. A band is named "output/kind_f_low_f_high" (the sim's
// default name would be the same for every band of one output; BuildRequest prefixes the
// scenario when there is only one). INVALID_ARGUMENT naming --metric and the text.
absl::StatusOr<v1::Metric> ParseMetricFlag(const std::string& text);

// --model: a topology name, or a definition file (a path ending in .yaml, .yml or .json, read
// as a sprung.v1.ModelDefinition) placed in `model->definition`. NOT_FOUND /
// PERMISSION_DENIED / INVALID_ARGUMENT naming the file when it cannot be read or parsed.
absl::Status SetModelFlag(const std::string& value, v1::ModelSpec* model);

// The catalogue entry of `model`: a built-in's from `catalogue` (nullptr when unknown), a
// definition's from compiling it here (`storage` holds it). INVALID_ARGUMENT naming the field
// of a bad definition.
absl::StatusOr<const sim::ModelInfo*> FindModelInfo(const v1::ModelSpec& model,
                                                    const sim::Catalogue& catalogue,
                                                    sim::ModelInfo* storage);

// Builds the request. `catalogue` supplies the model's outputs for the default metrics and
// series and whether it is dynamic; an unknown model is left for sim::Prepare to name.
// INVALID_ARGUMENT naming the flag or file field for a usage error; NOT_FOUND /
// PERMISSION_DENIED when --scenario cannot be read.
absl::StatusOr<v1::EvaluateRequest> BuildRequest(const RequestFlags& flags,
                                                 const sim::Catalogue& catalogue);

// usage errors -> kExitUsage, an unreadable file -> kExitFailure.
int ExitCodeForBuildError(const absl::Status& status);

}  // namespace sprung::cli

#endif  // SPRUNG_CLI_REQUEST_FLAGS_H_
