#include "worker/sim/models/defined_topology.h"

#include "Eigen/LU"
#include "Eigen/QR"
#include "absl/strings/str_join.h"
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/status_macros.h"
#include "common/text/suggest.h"
#include "worker/sim/elements/element_registry.h"
#include "worker/sim/models/defined_topology_internal.h"

namespace sprung::sim {
namespace defined_internal {

absl::StatusOr<Expression> DefinedTopology::Parse(const std::string& field,
                                                  const std::string& text) const {
  absl::StatusOr<Expression> e = Expression::Parse(text, parameter_index_);
  if (!e.ok()) return FieldError(field, std::string(e.status().message()));
  return e;
}

absl::Status DefinedTopology::AddParameters(const ModelDefinition& d) {
  SPRUNG_RETURN_IF_ERROR(CheckCount("parameters", d.parameters.size(),
                                    DefinitionLimits::kMaxParameters));
  for (size_t i = 0; i < d.parameters.size(); ++i) {
    const DefinitionParameter& p = d.parameters[i];
    const std::string field = absl::StrCat(kField, ".parameters[", i, "]");
    SPRUNG_RETURN_IF_ERROR(CheckName(field + ".name", p.name));
    if (parameter_index_.count(p.name) > 0) {
      return FieldError(field + ".name", absl::StrCat("duplicate parameter '", p.name, "'"));
    }
    ParameterInfo info{p.name, p.unit, p.description, p.default_value, p.min, p.max};
    if (p.min == 0.0 && p.max == 0.0) {
      info.min = -kOpenRange;
      info.max = kOpenRange;
    }
    if (!std::isfinite(info.min) || !std::isfinite(info.max) || info.min > info.max) {
      return FieldError(field, absl::StrFormat("min = %g must not exceed max = %g (both finite)",
                                               info.min, info.max));
    }
    if (absl::Status s = CheckParameterValue(info, p.name, p.default_value); !s.ok()) {
      return FieldError(field + ".default", std::string(s.message()));
    }
    parameter_index_[p.name] = static_cast<int>(info_.parameters.size());
    info_.parameters.push_back(std::move(info));
  }
  return absl::OkStatus();
}

absl::StatusOr<Expression> DefinedTopology::MassProperty(const std::string& field,
                                                         const std::string& body,
                                                         const std::string& what,
                                                         const std::string& text,
                                                         const char* unit,
                                                         const char* description) {
  double value = 0.0;
  if (!PlainNumber(text, &value)) return Parse(field, text);
  if (value <= 0.0) {
    return FieldError(field, absl::StrFormat("must be positive (got %g %s)", value, unit));
  }
  ParameterInfo info{absl::StrCat(body, ".", what), unit,
                     absl::StrCat(description, " of body ", body), value, kMinMass, kMaxMass};
  if (absl::Status s = CheckParameterValue(info, info.name, value); !s.ok()) {
    return FieldError(field, std::string(s.message()));
  }
  const int index = static_cast<int>(info_.parameters.size());
  info_.parameters.push_back(std::move(info));
  return Expression::Parameter(index);
}

absl::Status DefinedTopology::AddBodies(const ModelDefinition& d) {
  const std::string list = absl::StrCat(kField, ".bodies");
  if (d.bodies.empty()) return FieldError(list, "a model needs at least one body");
  SPRUNG_RETURN_IF_ERROR(CheckCount("bodies", d.bodies.size(), DefinitionLimits::kMaxBodies));
  static const char* const kInertia[3] = {"ixx", "iyy", "izz"};
  static const char* const kInertiaText[3] = {"roll", "pitch", "yaw"};
  for (size_t b = 0; b < d.bodies.size(); ++b) {
    const DefinitionBody& body = d.bodies[b];
    const std::string field = absl::StrCat(list, "[", b, "]");
    SPRUNG_RETURN_IF_ERROR(CheckName(field + ".name", body.name));
    SPRUNG_RETURN_IF_ERROR(CheckNewNode(field + ".name", body.name));
    BodyPlan plan;
    plan.name = body.name;
    plan.dof.fill(-1);
    if (body.mass.empty()) return FieldError(field + ".mass", "missing (kg)");
    SPRUNG_ASSIGN_OR_RETURN(plan.mass, MassProperty(field + ".mass", body.name, "mass", body.mass,
                                                    "kg", "mass"));
    plan.texts[0] = body.mass;
    const std::vector<std::string> dofs =
        body.dofs.empty() ? std::vector<std::string>{"z"} : body.dofs;
    for (size_t k = 0; k < dofs.size(); ++k) {
      const std::string dfield = absl::StrCat(field, ".dofs[", k, "]");
      const int axis = AxisIndex(dofs[k]);
      if (axis < 0) {
        return FieldError(dfield, text::UnknownNameMessage("DOF", dofs[k], AxisNames(0, 5)));
      }
      if (plan.dof[axis] >= 0) {
        return FieldError(dfield, absl::StrCat("duplicate DOF '", dofs[k], "'"));
      }
      if (dofs_.size() >= DefinitionLimits::kMaxDofs) {
        return FieldError(dfield, absl::StrCat("the model exceeds the limit of ",
                                               DefinitionLimits::kMaxDofs, " DOFs"));
      }
      plan.dof[axis] = static_cast<int>(dofs_.size());
      plan.axes.push_back(axis);
      // A point mass's one DOF is called by the body's name ("wheel"), others "body.pitch".
      dofs_.push_back(dofs.size() == 1 ? body.name : absl::StrCat(body.name, ".", dofs[k]));
    }
    const std::string* inertia[3] = {&body.ixx, &body.iyy, &body.izz};
    for (int r = 0; r < 3; ++r) {
      if (plan.dof[kRoll + r] < 0) continue;
      const std::string ifield = absl::StrCat(field, ".", kInertia[r]);
      if (inertia[r]->empty()) {
        return FieldError(ifield, absl::StrCat("missing (kg m^2): the body has the DOF ",
                                               kAxes[kRoll + r]));
      }
      SPRUNG_ASSIGN_OR_RETURN(
          plan.inertia[r],
          MassProperty(ifield, body.name, kInertia[r], *inertia[r], "kg m^2",
                       absl::StrCat(kInertiaText[r], " moment of inertia").c_str()));
      plan.texts[1 + r] = *inertia[r];
    }
    nodes_[body.name] = {Node::kPoint, static_cast<int>(points_.size())};
    point_names_.push_back(body.name);
    PointPlan centre;
    centre.body = static_cast<int>(b);
    centre.r = {Expression::Constant(0.0), Expression::Constant(0.0), Expression::Constant(0.0)};
    points_.push_back(std::move(centre));
    for (size_t k = 0; k < body.points.size(); ++k) {
      const DefinitionPoint& p = body.points[k];
      const std::string pfield = absl::StrCat(field, ".points[", k, "]");
      SPRUNG_RETURN_IF_ERROR(CheckName(pfield + ".name", p.name));
      SPRUNG_RETURN_IF_ERROR(CheckNewNode(pfield + ".name", p.name));
      if (points_.size() >= DefinitionLimits::kMaxPoints) {
        return FieldError(pfield, absl::StrCat("the model exceeds the limit of ",
                                               DefinitionLimits::kMaxPoints, " points"));
      }
      PointPlan point;
      point.body = static_cast<int>(b);
      const std::string* coords[3] = {&p.x, &p.y, &p.z};
      for (int a = 0; a < 3; ++a) {
        const std::string& text = coords[a]->empty() ? std::string("0") : *coords[a];
        SPRUNG_ASSIGN_OR_RETURN(point.r[a], Parse(absl::StrCat(pfield, ".", kAxes[a]), text));
      }
      nodes_[p.name] = {Node::kPoint, static_cast<int>(points_.size())};
      point_names_.push_back(p.name);
      points_.push_back(std::move(point));
    }
    body_index_[body.name] = static_cast<int>(bodies_.size());
    bodies_.push_back(std::move(plan));
  }
  return absl::OkStatus();
}

absl::Status DefinedTopology::AddInputs(const ModelDefinition& d) {
  SPRUNG_RETURN_IF_ERROR(CheckCount("inputs", d.inputs.size(), DefinitionLimits::kMaxInputs));
  for (size_t i = 0; i < d.inputs.size(); ++i) {
    const DefinitionInput& in = d.inputs[i];
    const std::string field = absl::StrCat(kField, ".inputs[", i, "]");
    SPRUNG_RETURN_IF_ERROR(CheckName(field + ".name", in.name));
    SPRUNG_RETURN_IF_ERROR(CheckNewNode(field + ".name", in.name));
    InputPlan plan;
    if (!in.kind.empty() && in.kind != "road" && in.kind != "frame") {
      return FieldError(field + ".kind",
                        text::UnknownNameMessage("input kind", in.kind, {"road", "frame"}));
    }
    plan.road = in.kind != "frame";
    if (!in.track.empty() && in.track != "left" && in.track != "right") {
      return FieldError(field + ".track",
                        text::UnknownNameMessage("track", in.track, {"left", "right"}));
    }
    plan.right = in.track == "right";
    SPRUNG_ASSIGN_OR_RETURN(plan.offset,
                            Parse(field + ".offset", in.offset.empty() ? "0" : in.offset));
    nodes_[in.name] = {Node::kInput, static_cast<int>(inputs_.size())};
    info_.input_channels.push_back(in.name);
    inputs_.push_back(std::move(plan));
  }
  return absl::OkStatus();
}

absl::Status DefinedTopology::CheckNewNode(const std::string& field,
                                          const std::string& name) const {
  if (name == kGround) return FieldError(field, "'ground' is the fixed frame; choose another name");
  if (nodes_.count(name) == 0) return absl::OkStatus();
  return FieldError(field, absl::StrCat("duplicate name '", name,
                                        "' (bodies, points and inputs share one namespace)"));
}

std::vector<std::string> DefinedTopology::NodeNames(bool with_inputs) const {
  std::vector<std::string> names = point_names_;
  if (with_inputs) {
    names.insert(names.end(), info_.input_channels.begin(), info_.input_channels.end());
    names.push_back(kGround);
  }
  return names;
}

absl::StatusOr<Node> DefinedTopology::FindNode(const std::string& field, const std::string& name,
                                               bool allow_input) const {
  if (name.empty()) {
    return FieldError(field, allow_input ? "missing: a point, a body, an input or 'ground'"
                                         : "missing: a point or a body");
  }
  if (allow_input && name == kGround) return Node{Node::kGroundNode, -1};
  auto it = nodes_.find(name);
  if (it == nodes_.end() || (!allow_input && it->second.kind == Node::kInput)) {
    const bool input = it != nodes_.end();
    return FieldError(field, input ? absl::StrCat("'", name,
                                                  "' is an input; a connection starts at a "
                                                  "point or a body (put the input in `to`)")
                                   : text::UnknownNameMessage(allow_input ? "point or input"
                                                                          : "point",
                                                              name, NodeNames(allow_input)));
  }
  return it->second;
}

absl::Status DefinedTopology::AddConnections(const ModelDefinition& d) {
  const std::string list = absl::StrCat(kField, ".connections");
  SPRUNG_RETURN_IF_ERROR(CheckCount("connections", d.connections.size(),
                                    DefinitionLimits::kMaxConnections));
  std::set<std::string, std::less<>> element_names;
  for (size_t c = 0; c < d.connections.size(); ++c) {
    const DefinitionConnection& dc = d.connections[c];
    const std::string field = absl::StrCat(list, "[", c, "]");
    SPRUNG_RETURN_IF_ERROR(CheckName(field + ".name", dc.name));
    if (connection_index_.count(dc.name) > 0) {
      return FieldError(field + ".name", absl::StrCat("duplicate connection '", dc.name, "'"));
    }
    ConnectionPlan plan;
    SPRUNG_ASSIGN_OR_RETURN(Node from, FindNode(field + ".from", dc.from, false));
    SPRUNG_ASSIGN_OR_RETURN(plan.to, FindNode(field + ".to", dc.to, true));
    plan.from = from.index;
    if (plan.to.kind == Node::kPoint && plan.to.index == plan.from) {
      return FieldError(field + ".to", absl::StrCat("the connection joins '", dc.from,
                                                    "' to itself"));
    }
    // Two points of one rigid body never move apart: such a row is a force of the body on
    // itself, not a restraint.
    if (plan.to.kind == Node::kPoint && points_[plan.to.index].body == points_[plan.from].body) {
      return FieldError(field + ".to",
                        absl::StrCat("'", dc.from, "' and '", dc.to, "' are on the same body ",
                                     bodies_[points_[plan.from].body].name,
                                     "; a connection joins two bodies"));
    }
    plan.direction = dc.direction.empty() ? kZ : AxisIndex(dc.direction);
    if (plan.direction < 0 || plan.direction > kZ) {
      return FieldError(field + ".direction",
                        text::UnknownNameMessage("direction", dc.direction, AxisNames(0, 2)));
    }
    ConnectionInfo info{dc.name, dc.description, {}};
    if (info.description.empty()) {
      info.description = absl::StrCat(dc.from, " to ", dc.to, " along ", kAxes[plan.direction]);
    }
    for (size_t e = 0; e < dc.elements.size(); ++e) {
      const DefinitionElement& de = dc.elements[e];
      const std::string efield = absl::StrCat(field, ".elements[", e, "]");
      SPRUNG_RETURN_IF_ERROR(CheckName(efield + ".name", de.name));
      if (!element_names.insert(de.name).second) {
        return FieldError(efield + ".name", absl::StrCat("duplicate element name '", de.name,
                                                         "' (names are unique in a model)"));
      }
      const ElementType* type = FindElementType(de.type);
      if (type == nullptr) return FieldError(efield + ".type", UnknownElementTypeMessage(de.type));
      BuiltinElement builtin{dc.name, de.name, de.type, {}, {}};
      for (const auto& [role, text] : de.parameters) {
        const std::string rfield = absl::StrCat(efield, ".parameters.", role);
        const int r = RoleIndex(*type, role);
        if (r < 0) return FieldError(rfield, UnknownRoleMessage(*type, role));
        double value = 0.0;
        if (PlainNumber(text, &value)) {
          const std::string name = absl::StrCat(de.name, ".", role);
          if (absl::Status s = CheckParameterValue(type->info.parameters[r], name, value);
              !s.ok()) {
            return FieldError(rfield, std::string(s.message()));
          }
          builtin.role_defaults.push_back({role, value});
          continue;
        }
        const int index = Lookup(parameter_index_, text);
        if (index < 0) {
          return FieldError(rfield, absl::StrCat("'", text,
                                                 "' is neither a number nor a declared "
                                                 "parameter ",
                                                 text::KnownNamesHint(text, Names(parameter_index_))));
        }
        builtin.roles.push_back({role, text});
        // The element may assume its role's range, which the declared parameter's may exceed:
        // every candidate's value is checked against it (CheckValues), the default here.
        bound_roles_.push_back({index, type->info.parameters[r], absl::StrCat(de.name, ".", role)});
        if (absl::Status s = CheckBoundRoles(DefaultValues()); !s.ok()) {
          return FieldError(rfield, absl::StrCat(s.message(), " at the parameter's default"));
        }
      }
      info.default_elements.push_back(absl::StrCat(de.name, ":", de.type));
      element_index_[de.name] = static_cast<int>(builtins_.size());
      builtins_.push_back(std::move(builtin));
    }
    connection_index_[dc.name] = static_cast<int>(info_.connections.size());
    info_.connections.push_back(std::move(info));
    connections_.push_back(plan);
  }
  return absl::OkStatus();
}

DefinedTopology::Geometry DefinedTopology::Evaluate(std::span<const double> values) const {
  Geometry g;
  for (const BodyPlan& b : bodies_) {
    std::array<double, 4> m = {b.mass.Evaluate(values), 0.0, 0.0, 0.0};
    for (int r = 0; r < 3; ++r) {
      if (b.dof[kRoll + r] >= 0) m[1 + r] = b.inertia[r].Evaluate(values);
    }
    g.body.push_back(m);
  }
  for (const PointPlan& p : points_) {
    g.point.push_back({p.r[0].Evaluate(values), p.r[1].Evaluate(values), p.r[2].Evaluate(values)});
  }
  return g;
}

void DefinedTopology::AddPointRow(int point, int axis, double sign, const Geometry& g,
                                  std::vector<double>* row) const {
  const BodyPlan& b = bodies_[points_[point].body];
  const std::array<double, 3>& r = g.point[point];
  // Coefficient of each rotation in the motion along `axis` (the kinematics in the header).
  std::array<double, 3> rotation{};
  if (axis == kX) rotation = {0.0, r[2], -r[1]};
  if (axis == kY) rotation = {-r[2], 0.0, r[0]};
  if (axis == kZ) rotation = {r[1], -r[0], 0.0};
  if (b.dof[axis] >= 0) (*row)[b.dof[axis]] += sign;
  for (int k = 0; k < 3; ++k) {
    if (b.dof[kRoll + k] >= 0) (*row)[b.dof[kRoll + k]] += sign * rotation[k];
  }
}

std::vector<ModelConnection> DefinedTopology::Rows(const Geometry& g,
                                                   std::vector<Connection> forces) const {
  std::vector<ModelConnection> out;
  for (size_t c = 0; c < connections_.size(); ++c) {
    const ConnectionPlan& plan = connections_[c];
    std::vector<double> dof(dofs_.size(), 0.0);
    std::vector<double> input(inputs_.size(), 0.0);
    AddPointRow(plan.from, plan.direction, 1.0, g, &dof);
    if (plan.to.kind == Node::kPoint) AddPointRow(plan.to.index, plan.direction, -1.0, g, &dof);
    if (plan.to.kind == Node::kInput) input[plan.to.index] = -1.0;
    out.push_back({forces.empty() ? Connection(info_.connections[c].name) : std::move(forces[c]),
                   std::move(dof), std::move(input)});
  }
  return out;
}

absl::Status DefinedTopology::CheckMassProperties(std::span<const double> values,
                                                  bool defaults) const {
  static const char* const kWhat[4] = {"mass", "ixx", "iyy", "izz"};
  static const char* const kUnit[4] = {"kg", "kg m^2", "kg m^2", "kg m^2"};
  const Geometry g = Evaluate(values);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    for (int k = 0; k < 4; ++k) {
      if (k > 0 && bodies_[b].dof[kRoll + k - 1] < 0) continue;
      const double v = g.body[b][k];
      if (std::isfinite(v) && v > 0.0) continue;
      const std::string message =
          absl::StrFormat("%s of body %s = %g %s (from '%s') must be positive%s", kWhat[k],
                          bodies_[b].name, v, kUnit[k], bodies_[b].texts[k],
                          defaults ? " at the parameters' defaults" : "");
      return defaults ? FieldError(absl::StrCat(kField, ".bodies[", b, "].", kWhat[k]), message)
                      : absl::InvalidArgumentError(message);
    }
  }
  // Geometry from expressions (a coordinate "1 / (a - b)") must stay finite too.
  for (size_t p = 0; p < points_.size(); ++p) {
    for (int a = 0; a < 3; ++a) {
      if (std::isfinite(g.point[p][a])) continue;
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s%s of point %s is %g%s", defaults ? absl::StrCat(kField, ".bodies: ") : "", kAxes[a],
          point_names_[p], g.point[p][a], defaults ? " at the parameters' defaults" : ""));
    }
  }
  for (size_t i = 0; i < inputs_.size(); ++i) {
    const double offset = inputs_[i].offset.Evaluate(values);
    if (std::isfinite(offset)) continue;
    return absl::InvalidArgumentError(absl::StrFormat(
        "%soffset of input %s is %g%s", defaults ? absl::StrCat(kField, ".inputs: ") : "",
        info_.input_channels[i], offset, defaults ? " at the parameters' defaults" : ""));
  }
  return absl::OkStatus();
}

absl::Status DefinedTopology::CheckValues(std::span<const double> model_values) const {
  SPRUNG_RETURN_IF_ERROR(CheckBoundRoles(model_values));
  return CheckMassProperties(model_values, false);
}

absl::Status DefinedTopology::CheckBoundRoles(std::span<const double> values) const {
  for (const BoundRole& b : bound_roles_) {
    if (absl::Status s = CheckParameterValue(b.role, b.name, values[b.parameter]); !s.ok()) {
      return absl::InvalidArgumentError(absl::StrCat(
          s.message(), " (from parameter ", info_.parameters[b.parameter].name, ")"));
    }
  }
  return absl::OkStatus();
}

std::vector<double> DefinedTopology::DefaultValues() const {
  std::vector<double> defaults;
  for (const ParameterInfo& p : info_.parameters) defaults.push_back(p.default_value);
  return defaults;
}

absl::Status DefinedTopology::CheckRestrained() {
  const std::vector<double> defaults = DefaultValues();
  SPRUNG_RETURN_IF_ERROR(CheckMassProperties(defaults, true));
  const std::vector<ModelConnection> rows = Rows(Evaluate(defaults), {});
  const int n = static_cast<int>(dofs_.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), n);
  for (size_t c = 0; c < rows.size(); ++c) {
    for (int i = 0; i < n; ++i) a(static_cast<Eigen::Index>(c), i) = rows[c].dof[i];
  }
  for (int i = 0; i < n; ++i) {
    // (No rows at all: every DOF is free. Eigen's maxCoeff of an empty column is undefined.)
    if (!rows.empty() && a.col(i).cwiseAbs().maxCoeff() > 0.0) continue;
    return FieldError(absl::StrCat(kField, ".connections"),
                      absl::StrCat("no connection restrains the DOF ", dofs_[i],
                                   " (a free mechanism); connect a point of its body along "
                                   "that motion"));
  }
  // Columns scaled to unit length, so a rotation (m per rad) and a translation compare.
  Eigen::MatrixXd scaled = a;
  for (int i = 0; i < n; ++i) scaled.col(i).normalize();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(scaled);
  qr.setThreshold(1e-9);
  if (qr.rank() == n) return absl::OkStatus();
  // Name the DOFs the free motion moves: the kernel vector's significant entries.
  Eigen::FullPivLU<Eigen::MatrixXd> lu(scaled);
  lu.setThreshold(1e-9);
  const Eigen::VectorXd free = lu.kernel().col(0);
  std::vector<std::string> moved;
  for (int i = 0; i < n; ++i) {
    if (std::abs(free[i]) > 1e-6 * free.cwiseAbs().maxCoeff()) moved.push_back(dofs_[i]);
  }
  return FieldError(absl::StrCat(kField, ".connections"),
                    absl::StrCat("the connections leave a combination of ",
                                 absl::StrJoin(moved, ", "),
                                 " free (a mechanism: ", n - qr.rank(),
                                 " motion(s) no connection resists); add connections or drop "
                                 "DOFs"));
}

absl::Status DefinedTopology::Init(const ModelDefinition& d) {
  SPRUNG_RETURN_IF_ERROR(CheckName(absl::StrCat(kField, ".name"), d.name));
  info_.name = d.name;
  info_.description = d.description.empty() ? "a model defined in the request" : d.description;
  info_.dynamic = true;
  SPRUNG_RETURN_IF_ERROR(AddParameters(d));
  SPRUNG_RETURN_IF_ERROR(AddBodies(d));
  SPRUNG_RETURN_IF_ERROR(AddInputs(d));
  SPRUNG_RETURN_IF_ERROR(AddConnections(d));
  SPRUNG_RETURN_IF_ERROR(AddOutputs(d));
  return CheckRestrained();
}

std::unique_ptr<DynamicModel> DefinedTopology::Build(const ParameterValues& values,
                                                     std::vector<Connection> connections) const {
  std::vector<double> v;
  v.reserve(info_.parameters.size());
  for (const ParameterInfo& p : info_.parameters) v.push_back(GetParameter(values, p.name));
  const Geometry g = Evaluate(v);
  const int n = static_cast<int>(dofs_.size());
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(n, n);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    for (int axis = 0; axis < 6; ++axis) {
      const int i = bodies_[b].dof[axis];
      if (i >= 0) mass(i, i) = g.body[b][axis < kRoll ? 0 : 1 + axis - kRoll];
    }
  }
  std::vector<InputChannel> inputs;
  for (size_t i = 0; i < inputs_.size(); ++i) {
    InputChannel in;
    in.name = info_.input_channels[i];
    in.axle_offset = inputs_[i].offset.Evaluate(v);
    in.takes_common_excitation = inputs_[i].road;
    in.right_track = inputs_[i].right;
    inputs.push_back(std::move(in));
  }
  std::vector<int> starts = {0};
  std::vector<Term> terms;
  for (const std::vector<OutputSource>& sources : outputs_) {
    for (const OutputSource& o : sources) AddTerms(o, g, connections, &terms);
    starts.push_back(static_cast<int>(terms.size()));
  }
  return std::make_unique<DefinedModel>(dofs_, std::move(mass), std::move(inputs),
                                        Rows(g, std::move(connections)), std::move(starts),
                                        std::move(terms));
}

}  // namespace defined_internal

absl::StatusOr<std::unique_ptr<DynamicTopology>> MakeDefinedTopology(
    const ModelDefinition& definition) {
  auto topology = std::make_unique<defined_internal::DefinedTopology>();
  SPRUNG_RETURN_IF_ERROR(topology->Init(definition));
  return topology;
}

}  // namespace sprung::sim
