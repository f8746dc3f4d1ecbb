// Model topologies: the kinds of model a request can name ("quarter_car", "zdt1", ...).
// A topology describes itself for the catalogue (ModelInfo) and builds what a candidate needs.
// Dynamic topologies build a DynamicModel from parameter values and the connections' force
// elements; static topologies (benchmark functions) evaluate outputs directly. Topologies are
// process-wide singletons, immutable and thread-safe.
//
// The built-in vehicles are definitions (models/*.yaml, defined_topology.h): adding a vehicle
// is adding a file there. Another kind of topology (a rig with its own equations,
// component_rig.cc) subclasses DynamicTopology and joins the list in Topologies() (topology.cc).
#ifndef SPRUNG_WORKER_SIM_MODELS_TOPOLOGY_H_
#define SPRUNG_WORKER_SIM_MODELS_TOPOLOGY_H_

#include <map>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "worker/sim/catalogue.h"
#include "worker/sim/elements/connection.h"
#include "worker/sim/models/dynamic_model.h"

namespace sprung::sim {

// Parameter values by name, as a topology's builder sees them (every model parameter present).
using ParameterValues = std::map<std::string, double, std::less<>>;

// REQUIRES: `name` present in `values`.
double GetParameter(const ParameterValues& values, std::string_view name);

// A force element a topology puts into one of its connections unless the request replaces the
// defaults. Its roles read model parameters (the quarter car's suspension spring k reads "ks").
struct BuiltinElement {
  std::string connection;
  std::string name;
  std::string type;
  std::vector<std::pair<std::string, std::string>> roles;  // role -> model parameter
  // Base values of roles not in `roles` (addressed as "<name>.<role>"); others take the type's
  // default.
  std::vector<std::pair<std::string, double>> role_defaults = {};
};

class Topology {
 public:
  virtual ~Topology() = default;
  // Catalogue entry. For static topologies the parameters are those at the default dimension.
  virtual const ModelInfo& info() const = 0;
  bool dynamic() const { return info().dynamic; }
};

class DynamicTopology : public Topology {
 public:
  virtual const std::vector<BuiltinElement>& builtin_elements() const = 0;
  // Builds the candidate's model. `connections` holds one Connection per info().connections
  // entry, in that order, with its force elements already made.
  // REQUIRES: every parameter of info() present in `values` and inside its valid range.
  virtual std::unique_ptr<DynamicModel> Build(const ParameterValues& values,
                                              std::vector<Connection> connections) const = 0;
  // Checks a candidate's model parameters (info().parameters order, each already inside its
  // range) beyond their ranges, e.g. a defined body's mass "m - m_seat" must stay positive.
  // INVALID_ARGUMENT naming the quantity. Build may assume it passed.
  virtual absl::Status CheckValues(std::span<const double> model_values) const {
    return absl::OkStatus();
  }
};

class StaticTopology : public Topology {
 public:
  virtual int min_dimension() const = 0;
  virtual int max_dimension() const = 0;
  // Variables x1..xn with their bounds. REQUIRES: min_dimension() <= n <= max_dimension().
  virtual std::vector<ParameterInfo> Variables(int n) const = 0;
  // Writes one value per info().outputs entry. REQUIRES: x.size() within the dimension limits.
  virtual void Evaluate(std::span<const double> x, std::span<double> out) const = 0;
};

// Every topology, dynamic first, in catalogue order.
const std::vector<const Topology*>& Topologies();

// nullptr when unknown.
const Topology* FindTopology(std::string_view name);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_MODELS_TOPOLOGY_H_
