// A ModelSpec checked against its topology (compiled, or built from ModelSpec.definition by
// defined_topology.h) once per request, then turned into one model per candidate. It owns the parameter table of the request: the topology's own parameters (for a
// static model: "n" and x1..xn), then "<element>.<role>" for every element the request adds in
// ModelSpec.connections. Base values are the catalogue defaults overridden by the spec's fixed
// values (ModelSpec.parameters and ElementSpec.parameters); a candidate overrides them again.
// Built-in elements read the model's parameters (the quarter car spring's k is "ks");
// ConnectionSpec.replace_defaults drops a connection's built-ins.
//
// Immutable after Compile; every method is const and thread-safe.
#ifndef SPRUNG_WORKER_SIM_MODELS_COMPILED_MODEL_H_
#define SPRUNG_WORKER_SIM_MODELS_COMPILED_MODEL_H_

#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "worker/sim/elements/element_registry.h"
#include "worker/sim/models/dynamic_model.h"
#include "worker/sim/models/topology.h"
#include "worker/sim/spec.h"

namespace sprung::sim {

class CompiledModel {
 public:
  // Checks topology, connections, element names, types and roles, fixed parameter names and a
  // static model's dimension. Errors are INVALID_ARGUMENT with a field path starting "model.",
  // e.g. "model.topology: unknown topology 'quarter_kar' (did you mean 'quarter_car'? known:
  // quarter_car, ...)": an unknown name gets common/text/suggest.h's hint. Parameter values
  // are not range-checked here (Resolve does that per candidate, since a candidate may
  // override a fixed value).
  static absl::StatusOr<std::unique_ptr<CompiledModel>> Compile(const ModelSpec& spec);

  const Topology& topology() const { return *topology_; }
  const ModelInfo& info() const { return topology_->info(); }
  const std::string& name() const { return topology_->info().name; }
  bool dynamic() const { return topology_->dynamic(); }

  // Every parameter a candidate may set, in the order Resolve returns values.
  const std::vector<ParameterInfo>& parameters() const { return parameters_; }
  // The names of parameters(), info().outputs and info().connections, in order (what the
  // "unknown parameter", "unknown output" and "unknown connection" errors list,
  // common/text/suggest.h).
  std::vector<std::string> ParameterNames() const;
  std::vector<std::string> OutputNames() const;
  std::vector<std::string> ConnectionNames() const;
  // Index in info().outputs, or -1.
  int OutputIndex(std::string_view output) const;
  // Index in info().input_channels, or -1.
  int InputIndex(std::string_view channel) const;

  // The values of parameters() for a candidate: base values replaced by `overrides`. Every
  // value is checked; errors are INVALID_ARGUMENT such as "unknown parameter 'kss' of model
  // quarter_car (did you mean 'ks'? known: ms, mu, ks, cs, kt, ct)" or "parameter ms = -1 is
  // outside [1, 100000] kg".
  absl::StatusOr<std::vector<double>> Resolve(const std::map<std::string, double>& overrides) const;

  // REQUIRES: dynamic(), values from Resolve.
  std::unique_ptr<DynamicModel> Instantiate(std::span<const double> values) const;

  // REQUIRES: !dynamic(), values from Resolve, out.size() == info().outputs.size().
  void EvaluateStatic(std::span<const double> values, std::span<double> out) const;

 private:
  // How to make one element of a connection: its type and, per role, the parameter index.
  struct ElementPlan {
    const ElementType* type;
    std::vector<int> role_parameter;
    std::string name;
  };

  CompiledModel() = default;
  absl::Status CompileStatic(const ModelSpec& spec);
  absl::Status CompileDynamic(const ModelSpec& spec);
  absl::Status ApplyFixedValues(const ModelSpec& spec);
  int ParameterIndex(std::string_view name) const;
  int AddParameter(ParameterInfo info, double base);

  const Topology* topology_ = nullptr;
  // The topology of a ModelSpec.definition, owned by this model (topology_ points to it).
  std::shared_ptr<const Topology> defined_;
  std::vector<ParameterInfo> parameters_;
  std::vector<double> base_;
  std::map<std::string, int, std::less<>> index_;
  int num_model_parameters_ = 0;  // leading entries of parameters_ that belong to the topology
  int dimension_ = 0;             // static models: n
  std::vector<std::vector<ElementPlan>> plans_;  // dynamic: per topology connection
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODELS_COMPILED_MODEL_H_
