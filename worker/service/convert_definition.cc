// ModelDefinition conversions. The definition's numbers travel as google.protobuf.Value (a
// number or an expression string) and live in the sim structs as expression text.
#include <charconv>
#include <string>

#include "worker/service/convert.h"
#include "worker/sim/models/expression.h"

namespace sprung::worker {
namespace {

// The shortest text that reads back as the same double.
std::string NumberText(double value) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, error == std::errc() ? end : buffer);
}

// Numbers and strings carry over; other kinds become text the expression parser refuses
// with the field's name.
std::string ExpressionText(const google::protobuf::Value& value) {
  switch (value.kind_case()) {
    case google::protobuf::Value::kNumberValue: return NumberText(value.number_value());
    case google::protobuf::Value::kStringValue: return value.string_value();
    case google::protobuf::Value::kBoolValue: return "<a boolean>";
    case google::protobuf::Value::kListValue: return "<a list>";
    case google::protobuf::Value::kStructValue: return "<an object>";
    default: return "";
  }
}

void SetExpression(const std::string& text, google::protobuf::Value* out) {
  if (text.empty()) return;
  double number = 0.0;
  if (sim::PlainNumber(text, &number)) {
    out->set_number_value(number);
  } else {
    out->set_string_value(text);
  }
}

bool HasValue(const google::protobuf::Value& v) {
  return v.kind_case() != google::protobuf::Value::KIND_NOT_SET;
}

sim::DefinitionOutput OutputToSim(const v1::DefinitionOutput& o) {
  sim::DefinitionOutput out{o.name(),      o.description(), o.point(),    o.body(),
                            o.connection(), o.input(),      o.direction(), o.quantity(),
                            o.scale(),     o.element(),     {}};
  for (const v1::DefinitionOutput& term : o.terms()) out.terms.push_back(OutputToSim(term));
  return out;
}

void OutputToProto(const sim::DefinitionOutput& o, v1::DefinitionOutput* out) {
  out->set_name(o.name);
  out->set_description(o.description);
  out->set_point(o.point);
  out->set_body(o.body);
  out->set_connection(o.connection);
  out->set_input(o.input);
  out->set_direction(o.direction);
  out->set_quantity(o.quantity);
  out->set_scale(o.scale);
  out->set_element(o.element);
  for (const sim::DefinitionOutput& term : o.terms) OutputToProto(term, out->add_terms());
}

}  // namespace

std::string ModelName(const v1::ModelSpec& model) {
  return model.topology().empty() && model.has_definition() ? model.definition().name()
                                                             : model.topology();
}

sim::ModelDefinition ToSim(const v1::ModelDefinition& d) {
  sim::ModelDefinition out;
  out.name = d.name();
  out.description = d.description();
  for (const v1::DefinitionParameter& p : d.parameters()) {
    out.parameters.push_back({p.name(), p.unit(), p.description(), p.default_(), p.min(), p.max()});
  }
  for (const v1::DefinitionBody& b : d.bodies()) {
    sim::DefinitionBody& body = out.bodies.emplace_back();
    body.name = b.name();
    body.mass = ExpressionText(b.mass());
    body.dofs.assign(b.dofs().begin(), b.dofs().end());
    body.ixx = ExpressionText(b.ixx());
    body.iyy = ExpressionText(b.iyy());
    body.izz = ExpressionText(b.izz());
    for (const v1::DefinitionPoint& p : b.points()) {
      body.points.push_back(
          {p.name(), ExpressionText(p.x()), ExpressionText(p.y()), ExpressionText(p.z())});
    }
  }
  for (const v1::DefinitionInput& i : d.inputs()) {
    out.inputs.push_back({i.name(), i.kind(), ExpressionText(i.offset()), i.track()});
  }
  for (const v1::DefinitionConnection& c : d.connections()) {
    sim::DefinitionConnection& connection = out.connections.emplace_back();
    connection.name = c.name();
    connection.description = c.description();
    connection.from = c.from();
    connection.to = c.to();
    connection.direction = c.direction();
    for (const v1::DefinitionElement& e : c.elements()) {
      sim::DefinitionElement& element = connection.elements.emplace_back();
      element.type = e.type();
      element.name = e.name();
      for (const auto& [role, value] : e.parameters()) {
        element.parameters[role] = HasValue(value) ? ExpressionText(value) : "<empty>";
      }
    }
  }
  for (const v1::DefinitionOutput& o : d.outputs()) out.outputs.push_back(OutputToSim(o));
  return out;
}

v1::ModelDefinition ToProto(const sim::ModelDefinition& d) {
  v1::ModelDefinition out;
  out.set_name(d.name);
  out.set_description(d.description);
  for (const sim::DefinitionParameter& p : d.parameters) {
    v1::DefinitionParameter* q = out.add_parameters();
    q->set_name(p.name);
    q->set_unit(p.unit);
    q->set_description(p.description);
    q->set_default_(p.default_value);
    q->set_min(p.min);
    q->set_max(p.max);
  }
  for (const sim::DefinitionBody& b : d.bodies) {
    v1::DefinitionBody* body = out.add_bodies();
    body->set_name(b.name);
    SetExpression(b.mass, body->mutable_mass());
    for (const std::string& dof : b.dofs) body->add_dofs(dof);
    if (!b.ixx.empty()) SetExpression(b.ixx, body->mutable_ixx());
    if (!b.iyy.empty()) SetExpression(b.iyy, body->mutable_iyy());
    if (!b.izz.empty()) SetExpression(b.izz, body->mutable_izz());
    for (const sim::DefinitionPoint& p : b.points) {
      v1::DefinitionPoint* point = body->add_points();
      point->set_name(p.name);
      if (!p.x.empty()) SetExpression(p.x, point->mutable_x());
      if (!p.y.empty()) SetExpression(p.y, point->mutable_y());
      if (!p.z.empty()) SetExpression(p.z, point->mutable_z());
    }
  }
  for (const sim::DefinitionInput& i : d.inputs) {
    v1::DefinitionInput* input = out.add_inputs();
    input->set_name(i.name);
    input->set_kind(i.kind);
    if (!i.offset.empty()) SetExpression(i.offset, input->mutable_offset());
    input->set_track(i.track);
  }
  for (const sim::DefinitionConnection& c : d.connections) {
    v1::DefinitionConnection* connection = out.add_connections();
    connection->set_name(c.name);
    connection->set_description(c.description);
    connection->set_from(c.from);
    connection->set_to(c.to);
    connection->set_direction(c.direction);
    for (const sim::DefinitionElement& e : c.elements) {
      v1::DefinitionElement* element = connection->add_elements();
      element->set_type(e.type);
      element->set_name(e.name);
      for (const auto& [role, text] : e.parameters) {
        SetExpression(text, &(*element->mutable_parameters())[role]);
      }
    }
  }
  for (const sim::DefinitionOutput& o : d.outputs) OutputToProto(o, out.add_outputs());
  return out;
}

}  // namespace sprung::worker
