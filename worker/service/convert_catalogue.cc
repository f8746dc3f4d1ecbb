// Catalogue conversions (ListModelsResponse), both directions.
#include <string>

#include "worker/service/convert.h"

namespace sprung::worker {
namespace {

void Fill(const sim::ParameterInfo& in, v1::ParameterInfo* out) {
  out->set_name(in.name);
  out->set_unit(in.unit);
  out->set_description(in.description);
  out->set_default_value(in.default_value);
  out->set_min(in.min);
  out->set_max(in.max);
}

sim::ParameterInfo FromProto(const v1::ParameterInfo& in) {
  return {in.name(), in.unit(), in.description(), in.default_value(), in.min(), in.max()};
}

void Fill(const sim::TypeInfo& in, v1::TypeInfo* out) {
  out->set_name(in.name);
  out->set_description(in.description);
  for (const auto& p : in.parameters) Fill(p, out->add_parameters());
}

sim::TypeInfo FromProto(const v1::TypeInfo& in) {
  sim::TypeInfo out{in.name(), in.description(), {}};
  for (const auto& p : in.parameters()) out.parameters.push_back(FromProto(p));
  return out;
}

void Fill(const sim::ModelInfo& in, v1::ModelInfo* out) {
  out->set_name(in.name);
  out->set_description(in.description);
  out->set_dynamic(in.dynamic);
  for (const auto& p : in.parameters) Fill(p, out->add_parameters());
  for (const auto& o : in.outputs) {
    v1::OutputInfo* info = out->add_outputs();
    info->set_name(o.name);
    info->set_unit(o.unit);
    info->set_description(o.description);
  }
  for (const auto& channel : in.input_channels) out->add_input_channels(channel);
  for (const auto& c : in.connections) {
    v1::ConnectionInfo* info = out->add_connections();
    info->set_name(c.name);
    info->set_description(c.description);
    for (const auto& e : c.default_elements) info->add_default_elements(e);
  }
}

sim::ModelInfo FromProto(const v1::ModelInfo& in) {
  sim::ModelInfo out;
  out.name = in.name();
  out.description = in.description();
  out.dynamic = in.dynamic();
  for (const auto& p : in.parameters()) out.parameters.push_back(FromProto(p));
  for (const auto& o : in.outputs()) {
    out.outputs.push_back({o.name(), o.unit(), o.description()});
  }
  out.input_channels.assign(in.input_channels().begin(), in.input_channels().end());
  for (const auto& c : in.connections()) {
    out.connections.push_back(
        {c.name(), c.description(), {c.default_elements().begin(), c.default_elements().end()}});
  }
  return out;
}

}  // namespace

v1::ListModelsResponse ToProto(const sim::Catalogue& catalogue) {
  v1::ListModelsResponse out;
  for (const auto& m : catalogue.models) Fill(m, out.add_models());
  for (const auto& t : catalogue.element_types) Fill(t, out.add_element_types());
  for (const auto& t : catalogue.excitation_types) Fill(t, out.add_excitation_types());
  for (const auto& t : catalogue.metric_kinds) Fill(t, out.add_metric_kinds());
  return out;
}

sim::Catalogue ToSim(const v1::ListModelsResponse& response) {
  sim::Catalogue out;
  for (const auto& m : response.models()) out.models.push_back(FromProto(m));
  for (const auto& t : response.element_types()) out.element_types.push_back(FromProto(t));
  for (const auto& t : response.excitation_types()) {
    out.excitation_types.push_back(FromProto(t));
  }
  for (const auto& t : response.metric_kinds()) out.metric_kinds.push_back(FromProto(t));
  return out;
}

}  // namespace sprung::worker
