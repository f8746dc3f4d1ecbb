// CreateStudy's check of algorithm.bayesian.warm_start against the stored studies, so that a
// study that is accepted can read its prior points (coordinator/study/warm_start.h): each id
// names a finished study the caller may read (`lookup` is the service's owner-checking
// lookup), holds this study's variables among its own, and recorded every objective and
// constraint of this study under the same name; together they hold at most
// kMaxWarmStartEvaluations evaluations. INVALID_ARGUMENT names the entry,
// "algorithm.bayesian.warm_start[1]: ...".
#ifndef SPRUNG_COORDINATOR_SERVICE_WARM_START_CHECK_H_
#define SPRUNG_COORDINATOR_SERVICE_WARM_START_CHECK_H_

#include <cstdint>
#include <functional>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "sprung/v1/studies.pb.h"
#include "storage/study_store.h"

namespace sprung::coordinator {

// Prior points a study may take in all: each is kept in every checkpoint and ranked at every
// Ask, so a larger prior costs more than it informs.
inline constexpr int64_t kMaxWarmStartEvaluations = 10'000;

using StudyLookup = std::function<absl::StatusOr<storage::StudyRecord>(const std::string& id)>;

absl::Status CheckWarmStart(const v1::StudySpec& spec, const StudyLookup& lookup);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_SERVICE_WARM_START_CHECK_H_
