// Request conversions (model, scenarios, metrics, series, candidates), both directions.
#include <map>
#include <memory>
#include <string>

#include "google/protobuf/map.h"
#include "worker/service/convert.h"

namespace sprung::worker {
namespace {

// std::map keeps the sim side ordered and deterministic whatever order the wire used.
std::map<std::string, double> ToStdMap(const google::protobuf::Map<std::string, double>& in) {
  return {in.begin(), in.end()};
}

void CopyToProtoMap(const std::map<std::string, double>& in,
                    google::protobuf::Map<std::string, double>* out) {
  for (const auto& [key, value] : in) (*out)[key] = value;
}

}  // namespace

sim::ModelSpec ToSim(const v1::ModelSpec& model) {
  sim::ModelSpec out;
  out.topology = model.topology();
  out.parameters = ToStdMap(model.parameters());
  for (const v1::Connection& connection : model.connections()) {
    sim::ConnectionSpec& c = out.connections.emplace_back();
    c.name = connection.name();
    c.replace_defaults = connection.replace_defaults();
    for (const v1::ForceElement& element : connection.elements()) {
      c.elements.push_back({element.type(), element.name(), ToStdMap(element.parameters())});
    }
  }
  if (model.has_definition()) {
    out.definition = std::make_shared<const sim::ModelDefinition>(ToSim(model.definition()));
  }
  return out;
}

sim::ExcitationSpec ToSim(const v1::Excitation& excitation) {
  sim::ExcitationSpec out;
  out.type = excitation.type();
  out.parameters = ToStdMap(excitation.parameters());
  out.road_class = excitation.road_class();
  out.time.assign(excitation.time().begin(), excitation.time().end());
  out.values.assign(excitation.values().begin(), excitation.values().end());
  return out;
}

sim::ScenarioSpec ToSim(const v1::Scenario& scenario) {
  sim::ScenarioSpec out;
  out.name = scenario.name();
  out.duration = scenario.duration();
  out.sample_rate = scenario.sample_rate();
  out.speed = scenario.speed();
  out.excitation = ToSim(scenario.excitation());
  for (const auto& [channel, excitation] : scenario.channels()) {
    out.channels[channel] = ToSim(excitation);
  }
  out.solver = {scenario.solver().method(), scenario.solver().rtol(), scenario.solver().atol(),
                scenario.solver().max_step(), scenario.solver().min_step()};
  return out;
}

sim::MetricSpec ToSim(const v1::Metric& metric) {
  sim::MetricSpec out;
  out.name = metric.name();
  out.scenario = metric.scenario();
  out.output = metric.output();
  out.kind = metric.kind();
  out.f_low = metric.f_low();
  out.f_high = metric.f_high();
  out.t_start = metric.t_start();
  out.t_end = metric.t_end();
  out.weighting = metric.weighting();
  return out;
}

sim::SeriesSpec ToSim(const v1::SeriesRequest& series) {
  return {series.scenario(), series.output()};
}

sim::Candidate ToSim(const v1::Candidate& candidate) {
  return {candidate.id(), ToStdMap(candidate.parameters())};
}

sim::EvaluateInput ToSimInput(const v1::EvaluateRequest& request) {
  sim::EvaluateInput out;
  out.model = ToSim(request.model());
  for (const v1::Scenario& s : request.scenarios()) out.scenarios.push_back(ToSim(s));
  for (const v1::Metric& m : request.metrics()) out.metrics.push_back(ToSim(m));
  for (const v1::SeriesRequest& s : request.series()) out.series.push_back(ToSim(s));
  return out;
}

std::vector<sim::Candidate> ToSimCandidates(const v1::EvaluateRequest& request) {
  std::vector<sim::Candidate> out;
  out.reserve(request.candidates_size());
  for (const v1::Candidate& c : request.candidates()) out.push_back(ToSim(c));
  return out;
}

v1::ModelSpec ToProto(const sim::ModelSpec& model) {
  v1::ModelSpec out;
  out.set_topology(model.topology);
  CopyToProtoMap(model.parameters, out.mutable_parameters());
  for (const sim::ConnectionSpec& connection : model.connections) {
    v1::Connection* c = out.add_connections();
    c->set_name(connection.name);
    c->set_replace_defaults(connection.replace_defaults);
    for (const sim::ElementSpec& element : connection.elements) {
      v1::ForceElement* e = c->add_elements();
      e->set_type(element.type);
      e->set_name(element.name);
      CopyToProtoMap(element.parameters, e->mutable_parameters());
    }
  }
  if (model.definition != nullptr) *out.mutable_definition() = ToProto(*model.definition);
  return out;
}

v1::Excitation ToProto(const sim::ExcitationSpec& excitation) {
  v1::Excitation out;
  out.set_type(excitation.type);
  CopyToProtoMap(excitation.parameters, out.mutable_parameters());
  out.set_road_class(excitation.road_class);
  out.mutable_time()->Add(excitation.time.begin(), excitation.time.end());
  out.mutable_values()->Add(excitation.values.begin(), excitation.values.end());
  return out;
}

v1::Scenario ToProto(const sim::ScenarioSpec& scenario) {
  v1::Scenario out;
  out.set_name(scenario.name);
  out.set_duration(scenario.duration);
  out.set_sample_rate(scenario.sample_rate);
  out.set_speed(scenario.speed);
  *out.mutable_excitation() = ToProto(scenario.excitation);
  for (const auto& [channel, excitation] : scenario.channels) {
    (*out.mutable_channels())[channel] = ToProto(excitation);
  }
  if (scenario.solver.method != "" || scenario.solver.rtol != 0.0 ||
      scenario.solver.atol != 0.0 || scenario.solver.max_step != 0.0 ||
      scenario.solver.min_step != 0.0) {
    v1::Solver* solver = out.mutable_solver();
    solver->set_method(scenario.solver.method);
    solver->set_rtol(scenario.solver.rtol);
    solver->set_atol(scenario.solver.atol);
    solver->set_max_step(scenario.solver.max_step);
    solver->set_min_step(scenario.solver.min_step);
  }
  return out;
}

v1::Metric ToProto(const sim::MetricSpec& metric) {
  v1::Metric out;
  out.set_name(metric.name);
  out.set_scenario(metric.scenario);
  out.set_output(metric.output);
  out.set_kind(metric.kind);
  out.set_f_low(metric.f_low);
  out.set_f_high(metric.f_high);
  out.set_t_start(metric.t_start);
  out.set_t_end(metric.t_end);
  out.set_weighting(metric.weighting);
  return out;
}

v1::SeriesRequest ToProto(const sim::SeriesSpec& series) {
  v1::SeriesRequest out;
  out.set_scenario(series.scenario);
  out.set_output(series.output);
  return out;
}

v1::Candidate ToProto(const sim::Candidate& candidate) {
  v1::Candidate out;
  out.set_id(candidate.id);
  CopyToProtoMap(candidate.parameters, out.mutable_parameters());
  return out;
}

v1::EvaluateRequest ToProtoRequest(const sim::EvaluateInput& input,
                                   const std::vector<sim::Candidate>& candidates) {
  v1::EvaluateRequest out;
  *out.mutable_model() = ToProto(input.model);
  for (const auto& s : input.scenarios) *out.add_scenarios() = ToProto(s);
  for (const auto& m : input.metrics) *out.add_metrics() = ToProto(m);
  for (const auto& s : input.series) *out.add_series() = ToProto(s);
  for (const auto& c : candidates) *out.add_candidates() = ToProto(c);
  return out;
}

}  // namespace sprung::worker
