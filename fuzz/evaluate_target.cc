// Fuzz target: the worker's request handling. The input is an EvaluateRequest in protobuf
// binary, as it arrives over gRPC; it goes through worker/service's conversion and
// sim::Prepare, then every candidate (at most kMaxCandidates) is evaluated, as the Simulator
// service does. Work per input is bounded by the product's own sim::Limits, tightened here to
// a few thousand samples per scenario so each input runs in milliseconds; any other way an
// input can make one evaluation run for long is a finding (docs/reliability.md).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "google/protobuf/stubs/logging.h"
#include "sprung/v1/simulator.pb.h"
#include "worker/service/convert.h"
#include "worker/sim/evaluate.h"

namespace {

constexpr int kMaxCandidates = 4;

sprung::sim::Limits FuzzLimits() {
  sprung::sim::Limits limits;
  limits.max_duration = 20.0;
  limits.max_sample_rate = 2000.0;
  limits.max_samples = 4000.0;
  return limits;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Protobuf logs every invalid UTF-8 string it refuses; the refusal is the outcome.
  static const bool quiet = (google::protobuf::SetLogHandler(nullptr), true);
  (void)quiet;
  sprung::v1::EvaluateRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return 0;
  const sprung::sim::EvaluateInput input = sprung::worker::ToSimInput(request);
  auto prepared = sprung::sim::Prepare(input, FuzzLimits());
  if (!prepared.ok()) return 0;
  std::vector<sprung::sim::Candidate> candidates = sprung::worker::ToSimCandidates(request);
  if (candidates.empty()) candidates.emplace_back();  // the defaults, as a study's first look
  int evaluated = 0;
  for (const sprung::sim::Candidate& candidate : candidates) {
    if (evaluated++ == kMaxCandidates) break;
    const sprung::sim::CandidateResult result = (*prepared)->Evaluate(candidate);
    // Back to the wire, as the service answers.
    (void)sprung::worker::ToProto(result);
  }
  return 0;
}
