// The catalogue: every model topology, force element type, excitation type and metric kind
// the sim library knows, with their parameters. Immutable after first use; thread-safe.
#ifndef SPRUNG_WORKER_SIM_CATALOGUE_H_
#define SPRUNG_WORKER_SIM_CATALOGUE_H_

#include <string>
#include <vector>

#include "worker/sim/spec.h"

namespace sprung::sim {

struct ConnectionInfo {
  std::string name;
  std::string description;
  std::vector<std::string> default_elements;  // "name:type"
};

struct ModelInfo {
  std::string name;
  std::string description;
  bool dynamic = true;  // false: static benchmark function, metrics use kind "value"
  std::vector<ParameterInfo> parameters;
  std::vector<OutputInfo> outputs;
  std::vector<std::string> input_channels;
  std::vector<ConnectionInfo> connections;
};

// A force element type, an excitation type or a metric kind.
struct TypeInfo {
  std::string name;
  std::string description;
  std::vector<ParameterInfo> parameters;
};

struct Catalogue {
  std::vector<ModelInfo> models;
  std::vector<TypeInfo> element_types;
  std::vector<TypeInfo> excitation_types;
  std::vector<TypeInfo> metric_kinds;
};

// The process-wide catalogue, built once.
const Catalogue& GetCatalogue();

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_CATALOGUE_H_
