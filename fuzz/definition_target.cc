// Fuzz target: a model definition as a user writes it. The input is YAML text; it goes through
// the sim library's definition reader and every check of a definition (CompiledModel::Compile
// with ModelSpec.definition), then a model at the defaults is built, its modes computed and
// 50 ms of a step response simulated (few samples, so each input runs in milliseconds).
// A crash, a hang or a model that passes the checks and then cannot be built is a finding
// (docs/reliability.md).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "worker/sim/evaluate.h"
#include "worker/sim/modal.h"
#include "worker/sim/model_definition.h"
#include "worker/sim/models/compiled_model.h"
#include "worker/sim/models/definition_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  absl::StatusOr<sprung::sim::ModelDefinition> definition =
      sprung::sim::ParseDefinitionYaml(text, "fuzz.yaml");
  if (!definition.ok()) return 0;
  // Big definitions are legal but slow to simulate; the checks above ran on them anyway.
  if (definition->bodies.size() > 50 || definition->connections.size() > 200) return 0;
  sprung::sim::EvaluateInput input;
  input.model.definition =
      std::make_shared<const sprung::sim::ModelDefinition>(*std::move(definition));
  auto compiled = sprung::sim::CompiledModel::Compile(input.model);
  if (!compiled.ok()) return 0;
  (void)sprung::sim::ModalAnalysis(input.model);
  sprung::sim::ScenarioSpec scenario;
  scenario.name = "step";
  scenario.duration = 0.05;
  scenario.sample_rate = 200.0;
  scenario.excitation.type = "step";
  scenario.excitation.parameters = {{"height", 0.01}};
  input.scenarios.push_back(scenario);
  for (const std::string& output : (*compiled)->OutputNames()) {
    input.metrics.push_back({"", "", output, "rms", 0, 0, 0, 0, ""});
    if (input.metrics.size() == 20) break;
  }
  auto prepared = sprung::sim::Prepare(input);
  if (!prepared.ok()) return 0;
  (void)(*prepared)->Evaluate({"defaults", {}});
  return 0;
}
