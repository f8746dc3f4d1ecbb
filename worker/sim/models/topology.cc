#include "worker/sim/models/topology.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "common/status_macros.h"
#include "worker/sim/models/benchmark_model.h"
#include "worker/sim/models/builtin_definitions.h"
#include "worker/sim/models/component_rig.h"
#include "worker/sim/models/defined_topology.h"
#include "worker/sim/models/definition_yaml.h"

namespace sprung::sim {
namespace {

// The built-in vehicles first, in this order; a file of models/ not named here follows them.
constexpr const char* kVehicleOrder[] = {"quarter_car", "half_car", "cab_3dof", "cab_6dof",
                                         "quarter_car_top_mount"};

int Rank(const std::string& file) {
  for (int i = 0; i < static_cast<int>(std::size(kVehicleOrder)); ++i) {
    if (file == std::string(kVehicleOrder[i]) + ".yaml") return i;
  }
  return static_cast<int>(std::size(kVehicleOrder));
}

// A built-in definition that does not read or check is a defect of this build: say which and
// stop, as SPRUNG_CHECK does.
std::unique_ptr<DynamicTopology> ReadBuiltin(const DefinitionFile& file) {
  const std::string source = std::string("models/") + file.name;
  absl::StatusOr<ModelDefinition> definition = ParseDefinitionYaml(file.text, source);
  absl::StatusOr<std::unique_ptr<DynamicTopology>> topology =
      definition.ok() ? MakeDefinedTopology(*definition)
                      : absl::StatusOr<std::unique_ptr<DynamicTopology>>(definition.status());
  if (!topology.ok()) {
    std::fprintf(stderr, "%s: built-in model does not load: %s\n", source.c_str(),
                 std::string(topology.status().message()).c_str());
    std::abort();
  }
  return *std::move(topology);
}

}  // namespace

double GetParameter(const ParameterValues& values, std::string_view name) {
  auto it = values.find(name);
  SPRUNG_CHECK(it != values.end());
  return it->second;
}

const std::vector<const Topology*>& Topologies() {
  static const std::vector<const Topology*>* const all = [] {
    auto* list = new std::vector<const Topology*>();
    std::vector<DefinitionFile> files = BuiltinDefinitionFiles();
    std::stable_sort(files.begin(), files.end(), [](const DefinitionFile& a, const DefinitionFile& b) {
      return Rank(a.name) < Rank(b.name);
    });
    // The topologies live as long as the process, like the list itself.
    for (const DefinitionFile& file : files) list->push_back(ReadBuiltin(file).release());
    list->push_back(&ComponentTestTopology());  // component rigs (identification)
    for (std::unique_ptr<StaticTopology>& t : MakeBenchmarkTopologies()) {
      list->push_back(t.release());
    }
    return list;
  }();
  return *all;
}

const Topology* FindTopology(std::string_view name) {
  for (const Topology* t : Topologies()) {
    if (t->info().name == name) return t;
  }
  return nullptr;
}

}  // namespace sprung::sim
