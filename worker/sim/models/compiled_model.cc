#include "worker/sim/models/compiled_model.h"

#include <cmath>
#include <set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/field_error.h"
#include "common/status_macros.h"
#include "common/text/suggest.h"
#include "worker/sim/models/benchmark_model.h"
#include "worker/sim/models/defined_topology.h"

namespace sprung::sim {
namespace {

std::vector<std::string> TopologyNames() {
  std::vector<std::string> names;
  for (const Topology* t : Topologies()) names.push_back(t->info().name);
  return names;
}

}  // namespace

absl::StatusOr<std::unique_ptr<CompiledModel>> CompiledModel::Compile(const ModelSpec& spec) {
  std::unique_ptr<CompiledModel> model(new CompiledModel());
  if (spec.definition != nullptr) {
    if (!spec.topology.empty() && spec.topology != spec.definition->name) {
      return FieldError("model.topology",
                        absl::StrCat("'", spec.topology, "' differs from model.definition.name '",
                                     spec.definition->name, "' (leave it empty or the same)"));
    }
    if (FindTopology(spec.definition->name) != nullptr) {
      return FieldError("model.definition.name",
                        absl::StrCat("'", spec.definition->name,
                                     "' is a built-in model; give the definition its own name"));
    }
    SPRUNG_ASSIGN_OR_RETURN(model->defined_, MakeDefinedTopology(*spec.definition));
    model->topology_ = model->defined_.get();
  } else {
    model->topology_ = FindTopology(spec.topology);
    if (model->topology_ == nullptr) {
      return FieldError("model.topology",
                        text::UnknownNameMessage("topology", spec.topology, TopologyNames()));
    }
  }
  const Topology* topology = model->topology_;
  SPRUNG_RETURN_IF_ERROR(topology->dynamic() ? model->CompileDynamic(spec)
                                             : model->CompileStatic(spec));
  SPRUNG_RETURN_IF_ERROR(model->ApplyFixedValues(spec));
  return model;
}

absl::Status CompiledModel::CompileStatic(const ModelSpec& spec) {
  const auto& topology = static_cast<const StaticTopology&>(*topology_);
  if (!spec.connections.empty()) {
    return FieldError("model.connections",
                      absl::StrCat("static model ", name(), " has no connections"));
  }
  // The dimension decides which parameters exist, so it is fixed per request, not per
  // candidate, and must be checked here.
  dimension_ = static_cast<int>(info().parameters[0].default_value);
  if (auto it = spec.parameters.find(kDimensionParameter); it != spec.parameters.end()) {
    const double n = it->second;
    if (!std::isfinite(n) || n != std::floor(n) || n < topology.min_dimension() ||
        n > topology.max_dimension()) {
      return FieldError("model.parameters.n",
                        absl::StrFormat("n = %g must be an integer in [%d, %d]", n,
                                        topology.min_dimension(), topology.max_dimension()));
    }
    dimension_ = static_cast<int>(n);
  }
  ParameterInfo n_info = info().parameters[0];
  AddParameter(n_info, dimension_);
  for (ParameterInfo& p : topology.Variables(dimension_)) {
    const double base = p.default_value;
    AddParameter(std::move(p), base);
  }
  num_model_parameters_ = static_cast<int>(parameters_.size());
  return absl::OkStatus();
}

absl::Status CompiledModel::CompileDynamic(const ModelSpec& spec) {
  const auto& topology = static_cast<const DynamicTopology&>(*topology_);
  for (const ParameterInfo& p : info().parameters) AddParameter(p, p.default_value);
  num_model_parameters_ = static_cast<int>(parameters_.size());

  const std::vector<ConnectionInfo>& connections = info().connections;
  std::vector<const ConnectionSpec*> by_connection(connections.size(), nullptr);
  for (size_t i = 0; i < spec.connections.size(); ++i) {
    const std::string field = absl::StrCat("model.connections[", i, "].name");
    int c = -1;
    for (size_t k = 0; k < connections.size(); ++k) {
      if (connections[k].name == spec.connections[i].name) c = static_cast<int>(k);
    }
    if (c < 0) {
      return FieldError(field, absl::StrCat("unknown connection '", spec.connections[i].name,
                                            "' of model ", name(), " ",
                                            text::KnownNamesHint(spec.connections[i].name,
                                                                 ConnectionNames())));
    }
    if (by_connection[c] != nullptr) {
      return FieldError(field, absl::StrCat("duplicate connection '", connections[c].name, "'"));
    }
    by_connection[c] = &spec.connections[i];
  }

  std::set<std::string, std::less<>> element_names;
  for (const BuiltinElement& b : topology.builtin_elements()) element_names.insert(b.name);
  plans_.resize(connections.size());
  for (size_t c = 0; c < connections.size(); ++c) {
    const ConnectionSpec* cs = by_connection[c];
    if (cs == nullptr || !cs->replace_defaults) {
      for (const BuiltinElement& b : topology.builtin_elements()) {
        if (b.connection != connections[c].name) continue;
        ElementPlan plan{FindElementType(b.type), {}, b.name};
        SPRUNG_CHECK(plan.type != nullptr);
        for (const ParameterInfo& role : plan.type->info.parameters) {
          int index = -1;
          for (const auto& [r, parameter] : b.roles) {
            if (r == role.name) index = ParameterIndex(parameter);
          }
          // A role the topology leaves unbound is addressed like a user element's role.
          if (index < 0) {
            double base = role.default_value;
            for (const auto& [r, value] : b.role_defaults) {
              if (r == role.name) base = value;
            }
            ParameterInfo unbound = role;
            unbound.name = absl::StrCat(b.name, ".", role.name);
            index = AddParameter(std::move(unbound), base);
          }
          plan.role_parameter.push_back(index);
        }
        plans_[c].push_back(std::move(plan));
      }
    }
    if (cs == nullptr) continue;
    size_t spec_index = 0;
    while (&spec.connections[spec_index] != cs) ++spec_index;
    for (size_t e = 0; e < cs->elements.size(); ++e) {
      const ElementSpec& es = cs->elements[e];
      const std::string field =
          absl::StrCat("model.connections[", spec_index, "].elements[", e, "]");
      if (es.name.empty() || es.name.find('.') != std::string::npos) {
        return FieldError(field + ".name", "element names must be non-empty and without '.'");
      }
      if (!element_names.insert(es.name).second) {
        return FieldError(field + ".name", absl::StrCat("duplicate element name '", es.name,
                                                        "' (names are unique in a model)"));
      }
      const ElementType* type = FindElementType(es.type);
      if (type == nullptr) {
        return FieldError(field + ".type", UnknownElementTypeMessage(es.type));
      }
      for (const auto& [role, value] : es.parameters) {
        if (RoleIndex(*type, role) < 0) {
          return FieldError(absl::StrCat(field, ".parameters.", role),
                            UnknownRoleMessage(*type, role));
        }
      }
      ElementPlan plan{type, {}, es.name};
      for (ParameterInfo role : type->info.parameters) {
        auto it = es.parameters.find(role.name);
        const double base = it != es.parameters.end() ? it->second : role.default_value;
        role.description = absl::StrCat(role.description, " of element ", es.name, " (", es.type,
                                        ") in connection ", connections[c].name);
        role.name = absl::StrCat(es.name, ".", role.name);
        plan.role_parameter.push_back(AddParameter(std::move(role), base));
      }
      plans_[c].push_back(std::move(plan));
    }
  }
  return absl::OkStatus();
}

absl::Status CompiledModel::ApplyFixedValues(const ModelSpec& spec) {
  for (const auto& [parameter, value] : spec.parameters) {
    const int i = ParameterIndex(parameter);
    // Element roles are set on the element itself, so only model parameters are valid here.
    if (i < 0 || i >= num_model_parameters_) {
      std::vector<std::string> known;
      for (int k = 0; k < num_model_parameters_; ++k) known.push_back(parameters_[k].name);
      return FieldError(absl::StrCat("model.parameters.", parameter),
                        absl::StrCat("unknown parameter '", parameter, "' of model ", name(), " ",
                                     text::KnownNamesHint(parameter, known)));
    }
    base_[i] = value;
  }
  return absl::OkStatus();
}

int CompiledModel::AddParameter(ParameterInfo info, double base) {
  const int index = static_cast<int>(parameters_.size());
  index_[info.name] = index;
  parameters_.push_back(std::move(info));
  base_.push_back(base);
  return index;
}

int CompiledModel::ParameterIndex(std::string_view name) const {
  auto it = index_.find(name);
  return it == index_.end() ? -1 : it->second;
}

std::vector<std::string> CompiledModel::ParameterNames() const {
  std::vector<std::string> names;
  for (const ParameterInfo& p : parameters_) names.push_back(p.name);
  return names;
}

std::vector<std::string> CompiledModel::ConnectionNames() const {
  std::vector<std::string> names;
  for (const ConnectionInfo& c : info().connections) names.push_back(c.name);
  return names;
}

std::vector<std::string> CompiledModel::OutputNames() const {
  std::vector<std::string> names;
  for (const OutputInfo& o : info().outputs) names.push_back(o.name);
  return names;
}

int CompiledModel::OutputIndex(std::string_view output) const {
  const std::vector<OutputInfo>& outputs = info().outputs;
  for (size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i].name == output) return static_cast<int>(i);
  }
  return -1;
}

int CompiledModel::InputIndex(std::string_view channel) const {
  const std::vector<std::string>& inputs = info().input_channels;
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (inputs[i] == channel) return static_cast<int>(i);
  }
  return -1;
}

absl::StatusOr<std::vector<double>> CompiledModel::Resolve(
    const std::map<std::string, double>& overrides) const {
  std::vector<double> values = base_;
  for (const auto& [parameter, value] : overrides) {
    const int i = ParameterIndex(parameter);
    if (i < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("unknown parameter '", parameter, "' of model ", name(), " ",
                       text::KnownNamesHint(parameter, ParameterNames())));
    }
    if (!dynamic() && i == 0 && value != base_[0]) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "parameter n is fixed by the model (n = %d) and cannot change per candidate",
          dimension_));
    }
    values[i] = value;
  }
  for (size_t i = 0; i < values.size(); ++i) {
    SPRUNG_RETURN_IF_ERROR(CheckParameterValue(parameters_[i], parameters_[i].name, values[i]));
  }
  if (dynamic()) {
    SPRUNG_RETURN_IF_ERROR(static_cast<const DynamicTopology&>(*topology_).CheckValues(
        std::span<const double>(values).first(num_model_parameters_)));
  }
  return values;
}

std::unique_ptr<DynamicModel> CompiledModel::Instantiate(std::span<const double> values) const {
  SPRUNG_CHECK(dynamic() && values.size() == parameters_.size());
  ParameterValues model_values;
  for (int i = 0; i < num_model_parameters_; ++i) model_values[parameters_[i].name] = values[i];
  std::vector<Connection> connections;
  std::vector<double> role_values;
  for (size_t c = 0; c < plans_.size(); ++c) {
    Connection connection(info().connections[c].name);
    for (const ElementPlan& plan : plans_[c]) {
      role_values.clear();
      for (int index : plan.role_parameter) role_values.push_back(values[index]);
      connection.Add(plan.type->make(role_values), plan.name);
    }
    connections.push_back(std::move(connection));
  }
  return static_cast<const DynamicTopology&>(*topology_)
      .Build(model_values, std::move(connections));
}

void CompiledModel::EvaluateStatic(std::span<const double> values, std::span<double> out) const {
  SPRUNG_CHECK(!dynamic() && values.size() == parameters_.size());
  static_cast<const StaticTopology&>(*topology_).Evaluate(values.subspan(1), out);
}

}  // namespace sprung::sim
