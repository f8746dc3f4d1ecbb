// Internals of defined_topology.cc and defined_outputs.cc: the checked plan of a definition
// (bodies, points, inputs, connections, outputs) and the model it builds per candidate. Not for
// use outside those two files.
#ifndef SPRUNG_WORKER_SIM_MODELS_DEFINED_TOPOLOGY_INTERNAL_H_
#define SPRUNG_WORKER_SIM_MODELS_DEFINED_TOPOLOGY_INTERNAL_H_

#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "common/field_error.h"
#include "worker/sim/model_definition.h"
#include "worker/sim/models/defined_topology.h"
#include "worker/sim/models/expression.h"
#include "worker/sim/models/topology.h"

namespace sprung::sim::defined_internal {

constexpr const char* kField = "model.definition";
constexpr std::array<const char*, 6> kAxes = {"x", "y", "z", "roll", "pitch", "yaw"};
enum Axis { kX = 0, kY, kZ, kRoll, kPitch, kYaw };
constexpr const char* kGround = "ground";
// The range of a declared parameter given none, and of the "<body>.mass" (kg) and inertia
// (kg m^2) parameters a plain number makes.
constexpr double kOpenRange = 1e12;
constexpr double kMinMass = 1e-6;
constexpr double kMaxMass = 1e9;

// "model.definition.<list>: N <list> exceed the limit of L" when count > limit.
inline absl::Status CheckCount(const char* list, std::size_t count, int limit) {
  if (count <= static_cast<std::size_t>(limit)) return absl::OkStatus();
  return FieldError(absl::StrCat(kField, ".", list),
                    absl::StrCat(count, " ", list, " exceed the limit of ", limit));
}

// The index `name` has in `index`, or -1; and the names, in index order, for errors.
inline int Lookup(const std::map<std::string, int, std::less<>>& index, std::string_view name) {
  auto it = index.find(name);
  return it == index.end() ? -1 : it->second;
}
inline std::vector<std::string> Names(const std::map<std::string, int, std::less<>>& index) {
  std::vector<std::string> names(index.size());
  for (const auto& [name, i] : index) names[i] = name;
  return names;
}

inline bool IsIdentifier(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

inline absl::Status CheckName(const std::string& field, const std::string& name) {
  if (IsIdentifier(name)) return absl::OkStatus();
  return FieldError(field, absl::StrCat("'", name,
                                        "' is not a name (letters, digits and '_', not "
                                        "starting with a digit)"));
}

inline int AxisIndex(const std::string& name) {
  for (int a = 0; a < 6; ++a) {
    if (name == kAxes[a]) return a;
  }
  return -1;
}

inline std::vector<std::string> AxisNames(int first, int last) {
  return {kAxes.begin() + first, kAxes.begin() + last + 1};
}

// Where a connection ends or an output looks: a point (a body's centre of gravity is one too),
// an input, or the ground.
struct Node {
  enum Kind { kPoint, kInput, kGroundNode } kind = kPoint;
  int index = -1;
};

struct BodyPlan {
  std::string name;
  Expression mass;
  std::array<Expression, 3> inertia;  // about x, y, z; used only for the body's rotations
  std::array<std::string, 4> texts;   // mass, ixx, iyy, izz as written (for errors)
  std::array<int, 6> dof;             // DOF index per axis, -1 when the body lacks it
  std::vector<int> axes;              // the body's DOFs' axes, in the order declared
};

struct PointPlan {
  int body = -1;
  std::array<Expression, 3> r;  // x, y, z from the centre of gravity
};

struct InputPlan {
  bool road = true;
  bool right = false;
  Expression offset;
};

struct ConnectionPlan {
  int from = -1;  // point
  Node to;
  int direction = kZ;
};

// One source of an output (an output is the sum of its sources): what it reads and how.
struct OutputSource {
  enum Kind { kPointMotion, kRotation, kConnection, kInputMotion, kElement } kind = kPointMotion;
  int index = -1;      // point, body, connection or input; kElement: the connection
  int axis = kZ;       // point: x/y/z; body: roll/pitch/yaw
  int derivative = 0;  // 0 displacement (deflection), 1 velocity (rate), 2 acceleration
  bool force = false;  // connection force
  std::string element;  // kElement: its name
  int quantity = -1;    // kElement: -1 its force, else ForceElement::Quantity's index
  double scale = 1.0;
};

// The snapshot arrays an output term reads; kElement calls an element.
enum Array { kQ = 0, kQd, kQdd, kU, kUd, kDeflection, kRate, kForce, kElementQuantity };

struct Term {
  Array array;
  int index;  // into the array; kElementQuantity: the connection
  double coefficient;
  int element = -1;   // kElementQuantity: index in the connection
  int quantity = -1;  // kElementQuantity: -1 force
};

class DefinedModel final : public DynamicModel {
 public:
  DefinedModel(std::vector<std::string> dofs, Eigen::MatrixXd mass,
               std::vector<InputChannel> inputs, std::vector<ModelConnection> connections,
               std::vector<int> starts, std::vector<Term> terms)
      : DynamicModel(std::move(dofs), std::move(mass), std::move(inputs), std::move(connections),
                     static_cast<int>(starts.size()) - 1),
        starts_(std::move(starts)),
        terms_(std::move(terms)) {}

  void Outputs(const Snapshot& s, double* out) const override {
    const std::array<const double*, 8> arrays = {s.q, s.qd, s.qdd, s.u, s.ud,
                                                 s.deflection, s.rate, s.force};
    for (int o = 0; o + 1 < static_cast<int>(starts_.size()); ++o) {
      double sum = 0.0;
      for (int t = starts_[o]; t < starts_[o + 1]; ++t) {
        const Term& term = terms_[t];
        sum += term.coefficient * (term.array == kElementQuantity
                                       ? ElementQuantity(s, term)
                                       : arrays[term.array][term.index]);
      }
      out[o] = sum;
    }
  }

 private:
  double ElementQuantity(const Snapshot& s, const Term& term) const {
    const Connection& c = connections()[term.index].forces;
    const ForceElement& e = c.element(term.element);
    const double* state = e.StateSize() > 0 && s.states != nullptr
                              ? s.states + state_offset(term.index) +
                                    c.element_state_offset(term.element)
                              : nullptr;
    const double x = s.deflection[term.index], v = s.rate[term.index];
    return term.quantity < 0 ? e.Force(x, v, state) : e.Quantity(term.quantity, x, v, state);
  }


  std::vector<int> starts_;  // output o's terms are [starts_[o], starts_[o + 1])
  std::vector<Term> terms_;
};

class DefinedTopology final : public DynamicTopology {
 public:
  absl::Status Init(const ModelDefinition& d);

  const ModelInfo& info() const override { return info_; }
  const std::vector<BuiltinElement>& builtin_elements() const override { return builtins_; }
  std::unique_ptr<DynamicModel> Build(const ParameterValues& values,
                                      std::vector<Connection> connections) const override;
  absl::Status CheckValues(std::span<const double> model_values) const override;

 private:
  // The geometry of one candidate: mass and inertias per body, coordinates per point.
  struct Geometry {
    std::vector<std::array<double, 4>> body;  // mass, ixx, iyy, izz
    std::vector<std::array<double, 3>> point;
  };

  absl::Status AddParameters(const ModelDefinition& d);
  absl::Status AddBodies(const ModelDefinition& d);
  absl::Status AddInputs(const ModelDefinition& d);
  absl::Status AddConnections(const ModelDefinition& d);
  absl::Status AddOutputs(const ModelDefinition& d);
  absl::Status CheckRestrained();

  absl::StatusOr<Expression> Parse(const std::string& field, const std::string& text) const;
  // A body's mass or inertia: a plain number becomes the parameter "<body>.<what>".
  absl::StatusOr<Expression> MassProperty(const std::string& field, const std::string& body,
                                          const std::string& what, const std::string& text,
                                          const char* unit, const char* description);
  absl::StatusOr<Node> FindNode(const std::string& field, const std::string& name,
                                bool allow_input) const;
  // OK when `name` is free for a new body, point or input.
  absl::Status CheckNewNode(const std::string& field, const std::string& name) const;
  std::vector<std::string> NodeNames(bool with_inputs) const;

  Geometry Evaluate(std::span<const double> values) const;
  // d(point motion along axis)/dq, dense over the DOFs.
  void AddPointRow(int point, int axis, double sign, const Geometry& g,
                   std::vector<double>* row) const;
  std::vector<ModelConnection> Rows(const Geometry& g, std::vector<Connection> forces) const;
  // One source of an output; `unit` receives its unit.
  absl::StatusOr<OutputSource> ParseSource(const DefinitionOutput& out, const std::string& field,
                                           std::string* unit) const;
  void AddTerms(const OutputSource& o, const Geometry& g,
                const std::vector<Connection>& connections, std::vector<Term>* terms) const;
  // A role bound to a declared parameter, checked against the role's own range.
  struct BoundRole {
    int parameter;
    ParameterInfo role;
    std::string name;  // "<element>.<role>"
  };
  absl::Status CheckBoundRoles(std::span<const double> values) const;
  std::vector<double> DefaultValues() const;
  // Masses and inertias positive, coordinates and offsets finite.
  absl::Status CheckMassProperties(std::span<const double> values, bool defaults) const;

  ModelInfo info_;
  std::vector<BuiltinElement> builtins_;
  // The declared parameters (the first of info_.parameters), for expressions and roles.
  Expression::Names parameter_index_;
  std::vector<BodyPlan> bodies_;
  std::vector<PointPlan> points_;
  std::vector<InputPlan> inputs_;
  std::vector<ConnectionPlan> connections_;
  std::vector<std::vector<OutputSource>> outputs_;
  // Name -> index of bodies_, info_.connections and builtins_, for outputs to look up.
  std::map<std::string, int, std::less<>> body_index_, connection_index_, element_index_;
  std::vector<BoundRole> bound_roles_;
  std::vector<std::string> dofs_;
  std::map<std::string, Node, std::less<>> nodes_;  // points (bodies included) and inputs
  std::vector<std::string> point_names_;
};

}  // namespace sprung::sim::defined_internal

#endif  // SPRUNG_WORKER_SIM_MODELS_DEFINED_TOPOLOGY_INTERNAL_H_
