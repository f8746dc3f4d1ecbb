// Reads a model definition from YAML (or JSON) text straight into the sim structs: the built-in
// catalogue (models/*.yaml, compiled into the library) is read here, without protobuf. The format is the protobuf JSON mapping of
// proto/sprung/v1/model_definition.proto written as YAML, field names as in the .proto, which
// is also what the CLI sends for a user's file; tests/defined_models_test.cc holds the two
// readers equal on every catalogue file. docs/models.md ("Writing a model") describes it.
//
// Unknown fields are refused with the nearest known name, so a typo is named, not ignored.
// Pure function; thread-safe.
#ifndef SPRUNG_WORKER_SIM_MODELS_DEFINITION_YAML_H_
#define SPRUNG_WORKER_SIM_MODELS_DEFINITION_YAML_H_

#include <string>

#include "absl/status/statusor.h"
#include "worker/sim/model_definition.h"

namespace sprung::sim {

// INVALID_ARGUMENT "<source>:<line>:<column>: <field path>: <what>" on a syntax error, an
// unknown field, a list where a map belongs (and so on) or a number that does not read as one.
// The definition's own checks are MakeDefinedTopology's (defined_topology.h).
absl::StatusOr<ModelDefinition> ParseDefinitionYaml(const std::string& text,
                                                    const std::string& source);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODELS_DEFINITION_YAML_H_
