// The sim library's mirror of proto/sprung/v1/model_definition.proto: a model written down in
// the request (bodies, points, inputs, connections, outputs). Every number that may depend on
// the definition's parameters is kept as expression text ("250", "l1 + l2"; empty = unset);
// worker/sim/models/defined_topology.h checks and builds it. Value types.
#ifndef SPRUNG_WORKER_SIM_MODEL_DEFINITION_H_
#define SPRUNG_WORKER_SIM_MODEL_DEFINITION_H_

#include <map>
#include <string>
#include <vector>

namespace sprung::sim {

struct DefinitionParameter {
  std::string name;
  std::string unit;
  std::string description;
  double default_value = 0.0;
  double min = 0.0;  // min = max = 0: [-1e12, 1e12]
  double max = 0.0;
};

struct DefinitionPoint {
  std::string name;
  std::string x, y, z;  // m from the body's centre of gravity, expressions
};

struct DefinitionBody {
  std::string name;
  std::string mass;               // kg, expression
  std::vector<std::string> dofs;  // of x, y, z, roll, pitch, yaw; empty: {"z"}
  std::string ixx, iyy, izz;      // kg m^2 about the centre of gravity, expressions
  std::vector<DefinitionPoint> points;
};

struct DefinitionInput {
  std::string name;
  std::string kind;    // "road" (default) or "frame"
  std::string offset;  // m behind the front axle, expression
  std::string track;   // "left" (default) or "right"
};

struct DefinitionElement {
  std::string type;
  std::string name;
  std::map<std::string, std::string> parameters;  // role -> number or parameter name
};

struct DefinitionConnection {
  std::string name;
  std::string description;
  std::string from;
  std::string to;
  std::string direction;  // "x", "y" or "z" (default)
  std::vector<DefinitionElement> elements;
};

struct DefinitionOutput {
  std::string name;
  std::string description;
  std::string point, body, connection, input;  // exactly one of these, element or terms
  std::string direction;
  std::string quantity;
  double scale = 0.0;  // 0 means 1
  std::string element = "";  // an element's own quantity ("force", or one its type has)
  std::vector<DefinitionOutput> terms = {};  // the sum of these (each with its own scale)
};

struct ModelDefinition {
  std::string name;
  std::string description;
  std::vector<DefinitionParameter> parameters;
  std::vector<DefinitionBody> bodies;
  std::vector<DefinitionInput> inputs;
  std::vector<DefinitionConnection> connections;
  std::vector<DefinitionOutput> outputs;  // empty: the defaults (defined_topology.h)
};

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODEL_DEFINITION_H_
