// Conversions between the Studies wire types and the coordinator's plain types (stored
// records, progress events). Pure functions; thread-safe.
#ifndef SPRUNG_COORDINATOR_SERVICE_STUDY_CONVERT_H_
#define SPRUNG_COORDINATOR_SERVICE_STUDY_CONVERT_H_

#include "coordinator/study/progress.h"
#include "sprung/v1/studies.pb.h"
#include "storage/study_store.h"

namespace sprung::coordinator {

v1::StudyState ToProto(storage::StudyState state);
// The stored spec bytes are parsed back into Study.spec.
v1::Study ToProto(const storage::StudyRecord& record);
v1::ProgressEvent ToProto(const Progress& progress);
v1::StoredEvaluation ToProto(const storage::EvaluationRecord& record);
// An event describing a study from its stored record (for studies not running here).
Progress ProgressFromRecord(const storage::StudyRecord& record);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_SERVICE_STUDY_CONVERT_H_
