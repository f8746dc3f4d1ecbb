// The outputs of a definition: checking them (ParseSource, AddOutputs) and turning them into
// the terms a candidate's model sums (AddTerms).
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

namespace sprung::sim::defined_internal {

absl::StatusOr<OutputSource> DefinedTopology::ParseSource(const DefinitionOutput& out,
                                                         const std::string& field,
                                                         std::string* unit) const {
  static const char* const kMotion[3] = {"displacement", "velocity", "acceleration"};
  static const char* const kLinearUnit[3] = {"m", "m/s", "m/s^2"};
  static const char* const kAngularUnit[3] = {"rad", "rad/s", "rad/s^2"};
  const int sources = !out.point.empty() + !out.body.empty() + !out.connection.empty() +
                      !out.input.empty() + !out.element.empty();
  if (sources != 1) {
    return FieldError(field, absl::StrCat("give exactly one of point, body, connection, input, "
                                          "element or terms (got ", sources, ")"));
  }
  OutputSource source;
  source.scale = out.scale == 0.0 ? 1.0 : out.scale;
  if (!std::isfinite(source.scale)) return FieldError(field + ".scale", "must be finite");
  auto one_of = [&](const std::vector<std::string>& known, int* index) -> absl::Status {
    for (size_t k = 0; k < known.size(); ++k) {
      if (out.quantity == known[k]) {
        *index = static_cast<int>(k);
        return absl::OkStatus();
      }
    }
    return FieldError(field + ".quantity",
                      text::UnknownNameMessage("quantity", out.quantity, known));
  };
  if (!out.point.empty() || !out.body.empty()) {
    const bool rotation = !out.body.empty();
    SPRUNG_RETURN_IF_ERROR(one_of(std::vector<std::string>(kMotion, kMotion + 3), &source.derivative));
    const int axis = AxisIndex(out.direction);
    const int first = rotation ? kRoll : kX;
    if (axis < first || axis > first + 2) {
      return FieldError(field + ".direction",
                        text::UnknownNameMessage(rotation ? "rotation" : "direction",
                                                 out.direction, AxisNames(first, first + 2)));
    }
    source.axis = axis;
    if (!rotation) {
      SPRUNG_ASSIGN_OR_RETURN(Node node, FindNode(field + ".point", out.point, false));
      source.kind = OutputSource::kPointMotion;
      source.index = node.index;
      *unit = kLinearUnit[source.derivative];
      return source;
    }
    source.index = Lookup(body_index_, out.body);
    if (source.index < 0) {
      return FieldError(field + ".body",
                        text::UnknownNameMessage("body", out.body, Names(body_index_)));
    }
    if (bodies_[source.index].dof[axis] < 0) {
      return FieldError(field + ".direction",
                        absl::StrCat("body ", out.body, " has no DOF ", out.direction));
    }
    source.kind = OutputSource::kRotation;
    *unit = kAngularUnit[source.derivative];
    return source;
  }
  if (!out.connection.empty()) {
    source.index = Lookup(connection_index_, out.connection);
    if (source.index < 0) {
      return FieldError(field + ".connection",
                        text::UnknownNameMessage("connection", out.connection,
                                                 Names(connection_index_)));
    }
    int q = 0;
    SPRUNG_RETURN_IF_ERROR(one_of({"deflection", "rate", "force"}, &q));
    source.kind = OutputSource::kConnection;
    source.force = q == 2;
    source.derivative = q == 1 ? 1 : 0;
    *unit = q == 2 ? "N" : kLinearUnit[source.derivative];
    return source;
  }
  if (!out.element.empty()) {
    const int e = Lookup(element_index_, out.element);
    if (e < 0) {
      return FieldError(field + ".element",
                        text::UnknownNameMessage("element", out.element, Names(element_index_)));
    }
    const BuiltinElement* element = &builtins_[e];
    const ElementType* type = FindElementType(element->type);
    std::vector<std::string> quantities = {"force"};
    for (const OutputInfo& q : type->quantities) quantities.push_back(q.name);
    int q = 0;
    SPRUNG_RETURN_IF_ERROR(one_of(quantities, &q));
    source.kind = OutputSource::kElement;
    source.index = Lookup(connection_index_, element->connection);
    source.element = element->name;
    source.quantity = q - 1;
    *unit = q == 0 ? "N" : type->quantities[q - 1].unit;
    return source;
  }
  SPRUNG_ASSIGN_OR_RETURN(Node node, FindNode(field + ".input", out.input, true));
  if (node.kind != Node::kInput) {
    return FieldError(field + ".input", absl::StrCat("'", out.input, "' is not an input ",
                                                     text::KnownNamesHint(out.input,
                                                                          info_.input_channels)));
  }
  SPRUNG_RETURN_IF_ERROR(one_of(std::vector<std::string>(kMotion, kMotion + 2), &source.derivative));
  source.kind = OutputSource::kInputMotion;
  source.index = node.index;
  *unit = kLinearUnit[source.derivative];
  return source;
}

absl::Status DefinedTopology::AddOutputs(const ModelDefinition& d) {
  const std::string list = absl::StrCat(kField, ".outputs");
  SPRUNG_RETURN_IF_ERROR(CheckCount("outputs", d.outputs.size(), DefinitionLimits::kMaxOutputs));
  std::set<std::string, std::less<>> names;
  int terms = 0;
  // Default names are made from the model's names and may meet ("p" + "_z_disp" is the input
  // "p_z" + "_disp"), so every name is checked, and the total is bounded like listed outputs.
  auto add = [&](std::vector<OutputSource> sources, OutputInfo info) -> absl::Status {
    if (!names.insert(info.name).second) {
      return FieldError(list, absl::StrCat("two outputs are called '", info.name,
                                           "'; list the outputs with names of their own"));
    }
    terms += static_cast<int>(sources.size());
    if (terms > DefinitionLimits::kMaxOutputs) {
      return FieldError(list, absl::StrCat("more than ", DefinitionLimits::kMaxOutputs,
                                           " output terms; list fewer outputs"));
    }
    outputs_.push_back(std::move(sources));
    info_.outputs.push_back(std::move(info));
    return absl::OkStatus();
  };
  if (d.outputs.empty()) {
    // Every DOF's motion, every connection's deflection and force, every input.
    static const char* const kSuffix[3] = {"disp", "vel", "acc"};
    static const char* const kMotion[3] = {"displacement", "velocity", "acceleration"};
    for (size_t b = 0; b < bodies_.size(); ++b) {
      for (int axis : bodies_[b].axes) {
        const bool rotation = axis >= kRoll;
        for (int k = 0; k < 3; ++k) {
          OutputSource source;
          source.kind = rotation ? OutputSource::kRotation : OutputSource::kPointMotion;
          // A body's centre of gravity is a point of the body's own name.
          source.index = rotation ? static_cast<int>(b) : nodes_.at(bodies_[b].name).index;
          source.axis = axis;
          source.derivative = k;
          static const char* const kLinearUnit[3] = {"m", "m/s", "m/s^2"};
          static const char* const kAngularUnit[3] = {"rad", "rad/s", "rad/s^2"};
          SPRUNG_RETURN_IF_ERROR(add(
              {source}, {absl::StrCat(bodies_[b].name, "_", kAxes[axis], "_", kSuffix[k]),
                         rotation ? kAngularUnit[k] : kLinearUnit[k],
                         absl::StrCat(kMotion[k], " of ", bodies_[b].name, " in ", kAxes[axis])}));
        }
      }
    }
    for (size_t c = 0; c < connections_.size(); ++c) {
      OutputSource source;
      source.kind = OutputSource::kConnection;
      source.index = static_cast<int>(c);
      const std::string& name = info_.connections[c].name;
      SPRUNG_RETURN_IF_ERROR(
          add({source}, {name + "_deflection", "m", "deflection of " + name + ", extension positive"}));
      source.force = true;
      SPRUNG_RETURN_IF_ERROR(
          add({source}, {name + "_force", "N", "force of " + name + ", tension positive"}));
    }
    for (size_t i = 0; i < inputs_.size(); ++i) {
      OutputSource source;
      source.kind = OutputSource::kInputMotion;
      source.index = static_cast<int>(i);
      const std::string& name = info_.input_channels[i];
      SPRUNG_RETURN_IF_ERROR(add({source}, {name + "_disp", "m", "displacement of input " + name}));
    }
    return absl::OkStatus();
  }
  for (size_t o = 0; o < d.outputs.size(); ++o) {
    const DefinitionOutput& out = d.outputs[o];
    const std::string field = absl::StrCat(list, "[", o, "]");
    SPRUNG_RETURN_IF_ERROR(CheckName(field + ".name", out.name));
    if (names.count(out.name) > 0) {
      return FieldError(field + ".name", absl::StrCat("duplicate output '", out.name, "'"));
    }
    OutputInfo info{out.name, "", out.description};
    std::vector<OutputSource> sources;
    if (out.terms.empty()) {
      SPRUNG_ASSIGN_OR_RETURN(OutputSource source, ParseSource(out, field, &info.unit));
      sources.push_back(std::move(source));
    } else {
      if (!out.point.empty() || !out.body.empty() || !out.connection.empty() ||
          !out.input.empty() || !out.element.empty()) {
        return FieldError(field, "give terms or one source, not both");
      }
      const double scale = out.scale == 0.0 ? 1.0 : out.scale;
      for (size_t t = 0; t < out.terms.size(); ++t) {
        const std::string tfield = absl::StrCat(field, ".terms[", t, "]");
        if (!out.terms[t].terms.empty()) return FieldError(tfield + ".terms", "terms do not nest");
        std::string unit;
        SPRUNG_ASSIGN_OR_RETURN(OutputSource source, ParseSource(out.terms[t], tfield, &unit));
        if (t > 0 && unit != info.unit) {
          return FieldError(tfield, absl::StrCat("adds ", unit, " to ", info.unit));
        }
        info.unit = unit;
        source.scale *= scale;
        sources.push_back(std::move(source));
      }
    }
    SPRUNG_RETURN_IF_ERROR(add(std::move(sources), std::move(info)));
  }
  return absl::OkStatus();
}

void DefinedTopology::AddTerms(const OutputSource& o, const Geometry& g,
                               const std::vector<Connection>& connections,
                               std::vector<Term>* terms) const {
  const Array motion = static_cast<Array>(kQ + o.derivative);
  switch (o.kind) {
    case OutputSource::kPointMotion: {
      std::vector<double> row(dofs_.size(), 0.0);
      AddPointRow(o.index, o.axis, 1.0, g, &row);
      // In the kinematics' order: the translation, then the rotations about the next two axes
      // in cyclic order (x: pitch, yaw; y: yaw, roll; z: roll, pitch).
      const BodyPlan& b = bodies_[points_[o.index].body];
      for (int axis : {o.axis, kRoll + (o.axis + 1) % 3, kRoll + (o.axis + 2) % 3}) {
        const int i = b.dof[axis];
        if (i >= 0 && row[i] != 0.0) terms->push_back({motion, i, o.scale * row[i]});
      }
      break;
    }
    case OutputSource::kRotation:
      terms->push_back({motion, bodies_[o.index].dof[o.axis], o.scale});
      break;
    case OutputSource::kConnection:
      terms->push_back({o.force ? kForce : (o.derivative == 1 ? kRate : kDeflection), o.index,
                        o.scale});
      break;
    case OutputSource::kInputMotion:
      terms->push_back({o.derivative == 1 ? kUd : kU, o.index, o.scale});
      break;
    case OutputSource::kElement: {
      // An element the request replaced (replace_defaults) reads 0.
      const int e = connections[o.index].ElementIndex(o.element);
      if (e >= 0) terms->push_back({kElementQuantity, o.index, o.scale, e, o.quantity});
      break;
    }
  }
}

}  // namespace sprung::sim::defined_internal
