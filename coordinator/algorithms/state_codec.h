// JSON encoding of algorithm state for Checkpoint/Restore. Doubles travel as the 16 hex
// digits of their IEEE 754 bit pattern, so every value (including -0.0, infinities and NaN
// payloads) round-trips bit for bit, which decimal text cannot promise and JSON cannot hold.
// The *FromJson readers throw (nlohmann::json exceptions, std::invalid_argument) on a malformed
// document; Restore catches them at its edge (RestoreGuard) so none crosses our interfaces.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_STATE_CODEC_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_STATE_CODEC_H_

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/random.h"
#include "coordinator/algorithms/algorithm.h"
#include "coordinator/algorithms/pareto.h"
#include "nlohmann/json.hpp"

namespace sprung::coordinator {

std::string DoubleToHex(double value);
double DoubleFromHex(const std::string& hex);  // throws std::invalid_argument if bad

nlohmann::json DoublesToJson(const std::vector<double>& values);
std::vector<double> DoublesFromJson(const nlohmann::json& j);

nlohmann::json IndividualToJson(const Individual& ind);
Individual IndividualFromJson(const nlohmann::json& j);

nlohmann::json CandidateToJson(const CandidatePoint& c);
CandidatePoint CandidateFromJson(const nlohmann::json& j);

// The problem's shape (variables, bounds, levels, counts), stored in a checkpoint so it is
// refused by an instance built for another problem.
nlohmann::json ProblemToJson(const Problem& problem);

// Runs `body`, turning any exception it throws into INVALID_ARGUMENT
// "checkpoint is malformed: ...".
absl::Status RestoreGuard(const std::function<absl::Status()>& body);

// INVALID_ARGUMENT naming the first key whose value differs, when a checkpoint's recorded
// options differ from the instance's: continuing with other options would not continue the
// same run.
absl::Status CheckSameOptions(const nlohmann::json& expected, const nlohmann::json& stored);

// The opening every algorithm's Restore shares: checks the checkpoint's "format", "options" and
// "problem" against the restoring instance (INVALID_ARGUMENT naming what differs) and returns
// the random engine's stored state. Throws, like the *FromJson readers, on a missing key.
absl::StatusOr<Random::State> CheckCheckpointHeader(const nlohmann::json& state,
                                                    std::string_view format,
                                                    const nlohmann::json& options,
                                                    const Problem& problem);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_STATE_CODEC_H_
