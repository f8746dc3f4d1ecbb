// Server-streaming reactors of the Studies service: WatchStudy (progress events until the
// study ends) and ListEvaluations (stored rows, fetched a page at a time). Each reactor owns
// itself and is deleted in OnDone, as gRPC's callback API expects.
#ifndef SPRUNG_COORDINATOR_SERVICE_WATCH_REACTORS_H_
#define SPRUNG_COORDINATOR_SERVICE_WATCH_REACTORS_H_

#include <cstdint>
#include <string>

#include "grpcpp/grpcpp.h"
#include "sprung/v1/studies.pb.h"

namespace sprung::coordinator {

class StudiesService;

// `caller`: the authenticated owner, or empty when the server checks no tokens (see
// StudiesService::LookupStudy).
grpc::ServerWriteReactor<v1::ProgressEvent>* NewWatchReactor(StudiesService* service,
                                                             const std::string& study_id,
                                                             const std::string& caller);

grpc::ServerWriteReactor<v1::StoredEvaluation>* NewListEvaluationsReactor(
    StudiesService* service, const v1::ListEvaluationsRequest& request,
    const std::string& caller);

// WatchStudy streams open now, in this process (the coordinator's sprung_watchers metric).
int64_t ActiveWatchStreams();

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_SERVICE_WATCH_REACTORS_H_
