// Conversions between the wire types of proto/sprung/v1 and the plain structs of worker/sim.
// This is where proto types stop: worker/sim never sees them, and the coordinator's
// dispatch layer uses these same functions so both sides agree on every field.
//
// Every conversion is a field-by-field copy and cannot fail; validation is sim::Prepare's job
// (it names the offending field). Pure functions; thread-safe.
#ifndef SPRUNG_WORKER_SERVICE_CONVERT_H_
#define SPRUNG_WORKER_SERVICE_CONVERT_H_

#include <string>
#include <vector>

#include "sprung/v1/common.pb.h"
#include "sprung/v1/simulator.pb.h"
#include "worker/sim/catalogue.h"
#include "worker/sim/model_definition.h"
#include "worker/sim/spec.h"

namespace sprung::worker {

// ---- Request side: proto -> sim.
sim::ModelSpec ToSim(const v1::ModelSpec& model);
// What outputs and reports call the model: its topology, or its definition's name.
std::string ModelName(const v1::ModelSpec& model);
sim::ModelDefinition ToSim(const v1::ModelDefinition& definition);
sim::ExcitationSpec ToSim(const v1::Excitation& excitation);
sim::ScenarioSpec ToSim(const v1::Scenario& scenario);
sim::MetricSpec ToSim(const v1::Metric& metric);
sim::SeriesSpec ToSim(const v1::SeriesRequest& series);
sim::Candidate ToSim(const v1::Candidate& candidate);
// Everything but the candidates (those are evaluated one by one against the prepared input).
sim::EvaluateInput ToSimInput(const v1::EvaluateRequest& request);
std::vector<sim::Candidate> ToSimCandidates(const v1::EvaluateRequest& request);

// ---- Request side: sim -> proto (the coordinator and the CLI build requests from sim types).
v1::ModelSpec ToProto(const sim::ModelSpec& model);
v1::ModelDefinition ToProto(const sim::ModelDefinition& definition);
v1::Excitation ToProto(const sim::ExcitationSpec& excitation);
v1::Scenario ToProto(const sim::ScenarioSpec& scenario);
v1::Metric ToProto(const sim::MetricSpec& metric);
v1::SeriesRequest ToProto(const sim::SeriesSpec& series);
v1::Candidate ToProto(const sim::Candidate& candidate);
v1::EvaluateRequest ToProtoRequest(const sim::EvaluateInput& input,
                                   const std::vector<sim::Candidate>& candidates);

// ---- Results, both ways. STATUS_UNSPECIFIED (a peer that never set it) reads as kFailed
// with a message saying so, so a result is never mistaken for a success.
v1::Evaluation ToProto(const sim::CandidateResult& result);
sim::CandidateResult ToSim(const v1::Evaluation& evaluation);
v1::Evaluation::Status ToProto(sim::EvaluationStatus status);
v1::TimeSeries ToProto(const sim::TimeSeries& series);
sim::TimeSeries ToSim(const v1::TimeSeries& series);

// ---- Catalogue, both ways (the CLI reads a remote worker's catalogue back into sim types).
v1::ListModelsResponse ToProto(const sim::Catalogue& catalogue);
sim::Catalogue ToSim(const v1::ListModelsResponse& response);

}  // namespace sprung::worker

#endif  // SPRUNG_WORKER_SERVICE_CONVERT_H_
