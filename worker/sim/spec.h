// Plain descriptions of what to simulate and what came out: the sim library's mirror of
// proto/sprung/v1/common.proto (the service layer converts between the two).
// Value types; no thread-safety concerns beyond those of std containers.
#ifndef SPRUNG_WORKER_SIM_SPEC_H_
#define SPRUNG_WORKER_SIM_SPEC_H_

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sprung::sim {

struct ModelDefinition;  // worker/sim/model_definition.h

// Name, unit, default and inclusive valid range of one parameter.
struct ParameterInfo {
  std::string name;
  std::string unit;
  std::string description;
  double default_value = 0.0;
  double min = 0.0;
  double max = 0.0;
};

struct OutputInfo {
  std::string name;
  std::string unit;
  std::string description;
};

struct ElementSpec {
  std::string type;
  std::string name;
  std::map<std::string, double> parameters;  // role -> value
};

struct ConnectionSpec {
  std::string name;
  bool replace_defaults = false;
  std::vector<ElementSpec> elements;
};

struct ModelSpec {
  std::string topology;
  std::vector<ConnectionSpec> connections;
  std::map<std::string, double> parameters;
  // A model of the user's own; then `topology` is empty or the definition's name. Shared and
  // immutable, since specs are copied per identification step and per request.
  std::shared_ptr<const ModelDefinition> definition = nullptr;
};

struct ExcitationSpec {
  std::string type;
  std::map<std::string, double> parameters;
  std::string road_class;
  std::vector<double> time;
  std::vector<double> values;
};

// The scenario's solver settings as the request gives them; empty and zero keep the defaults
// (worker/sim/solver/solver_settings.h resolves and checks them).
struct SolverSpec {
  std::string method;
  double rtol = 0.0;
  double atol = 0.0;
  double max_step = 0.0;
  double min_step = 0.0;
};

struct ScenarioSpec {
  std::string name;
  double duration = 0.0;     // s
  double sample_rate = 0.0;  // Hz
  double speed = 0.0;        // m/s
  ExcitationSpec excitation;
  std::map<std::string, ExcitationSpec> channels;
  SolverSpec solver;
};

struct MetricSpec {
  std::string name;  // empty: "<scenario>/<output>/<kind>"
  std::string scenario;
  std::string output;
  std::string kind;
  double f_low = 0.0;
  double f_high = 0.0;
  double t_start = 0.0;
  double t_end = 0.0;
  // ISO 2631-1 kinds: "wk", "wd", "wf" or "none"; total_value: "health" (default), "comfort"
  // or "kx,ky,kz" (worker/sim/metrics/metric.h).
  std::string weighting;
};

struct SeriesSpec {
  std::string scenario;
  std::string output;
};

struct Candidate {
  std::string id;
  std::map<std::string, double> parameters;
};

struct TimeSeries {
  std::string scenario;
  std::string output;
  double sample_rate = 0.0;
  std::vector<double> values;
};

enum class EvaluationStatus { kOk, kInvalid, kFailed };

struct CandidateResult {
  std::string candidate_id;
  EvaluationStatus status = EvaluationStatus::kOk;
  std::string message;
  std::map<std::string, double> metrics;
  double sim_seconds = 0.0;
  std::vector<TimeSeries> series;
};

// One evaluation request: a model, its load cases, what to measure, what to record.
struct EvaluateInput {
  ModelSpec model;
  std::vector<ScenarioSpec> scenarios;
  std::vector<MetricSpec> metrics;
  std::vector<SeriesSpec> series;
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_SPEC_H_
