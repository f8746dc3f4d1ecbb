// Result conversions (Evaluation, TimeSeries), both directions.
#include <string>

#include "worker/service/convert.h"

namespace sprung::worker {

v1::Evaluation::Status ToProto(sim::EvaluationStatus status) {
  switch (status) {
    case sim::EvaluationStatus::kOk:
      return v1::Evaluation::OK;
    case sim::EvaluationStatus::kInvalid:
      return v1::Evaluation::INVALID;
    case sim::EvaluationStatus::kFailed:
      return v1::Evaluation::FAILED;
  }
  return v1::Evaluation::FAILED;  // unreachable with a valid enum value
}

v1::TimeSeries ToProto(const sim::TimeSeries& series) {
  v1::TimeSeries out;
  out.set_scenario(series.scenario);
  out.set_output(series.output);
  out.set_sample_rate(series.sample_rate);
  out.mutable_values()->Add(series.values.begin(), series.values.end());
  return out;
}

sim::TimeSeries ToSim(const v1::TimeSeries& series) {
  sim::TimeSeries out;
  out.scenario = series.scenario();
  out.output = series.output();
  out.sample_rate = series.sample_rate();
  out.values.assign(series.values().begin(), series.values().end());
  return out;
}

v1::Evaluation ToProto(const sim::CandidateResult& result) {
  v1::Evaluation out;
  out.set_candidate_id(result.candidate_id);
  out.set_status(ToProto(result.status));
  out.set_message(result.message);
  for (const auto& [name, value] : result.metrics) (*out.mutable_metrics())[name] = value;
  out.set_sim_seconds(result.sim_seconds);
  for (const sim::TimeSeries& s : result.series) *out.add_series() = ToProto(s);
  return out;
}

sim::CandidateResult ToSim(const v1::Evaluation& evaluation) {
  sim::CandidateResult out;
  out.candidate_id = evaluation.candidate_id();
  out.message = evaluation.message();
  switch (evaluation.status()) {
    case v1::Evaluation::OK:
      out.status = sim::EvaluationStatus::kOk;
      break;
    case v1::Evaluation::INVALID:
      out.status = sim::EvaluationStatus::kInvalid;
      break;
    case v1::Evaluation::FAILED:
      out.status = sim::EvaluationStatus::kFailed;
      break;
    default:
      // A peer that never set the status (or a newer enum value) must not count as OK.
      out.status = sim::EvaluationStatus::kFailed;
      if (out.message.empty()) out.message = "evaluation status not set by the worker";
      break;
  }
  out.metrics = {evaluation.metrics().begin(), evaluation.metrics().end()};
  out.sim_seconds = evaluation.sim_seconds();
  for (const v1::TimeSeries& s : evaluation.series()) out.series.push_back(ToSim(s));
  return out;
}

}  // namespace sprung::worker
