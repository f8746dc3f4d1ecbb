// The coordinator's metric families (docs/dashboard.md lists them with their meaning):
//
//   sprung_worker_call_seconds{outcome}    histogram, every worker Evaluate call
//   sprung_worker_calls_total              counter, calls started
//   sprung_worker_call_failures_total      counter, calls that failed (retried or reported)
//   sprung_worker_call_retries_total       counter, batches sent again after a failure
//   sprung_dispatch_batches_in_flight      gauge, batches on a worker now
//   sprung_dispatch_batches_queued         gauge, batches waiting for a worker
//   sprung_worker_targets{state}           gauge, targets configured / backing off
//   sprung_studies{state}                  gauge, stored studies by state
//   sprung_watchers                        gauge, WatchStudy streams open
// (sprung_evaluations_total and sprung_db_write_seconds come from MeteredStudyStore.)
//
// Thread-safe; the registry and the objects read at scrape time must outlive the scrapes.
#ifndef SPRUNG_COORDINATOR_HTTP_COORDINATOR_METRICS_H_
#define SPRUNG_COORDINATOR_HTTP_COORDINATOR_METRICS_H_

#include <functional>

#include "coordinator/dispatch/grpc/grpc_evaluator.h"
#include "coordinator/metrics/registry.h"
#include "storage/study_store.h"

namespace sprung::http {

// For GrpcEvaluatorOptions::on_call_done: observes sprung_worker_call_seconds.
std::function<void(double, bool)> WorkerCallObserver(metrics::Registry* registry);

// The dispatcher's counters and gauges, read from GrpcEvaluator::GetStats() at scrape time.
void RegisterDispatchMetrics(metrics::Registry* registry,
                             const coordinator::GrpcEvaluator* evaluator);

// sprung_studies{state} (one stored-study listing per scrape; every state is reported, 0
// included, so no series vanishes when its count drops to 0) and sprung_watchers.
void RegisterStudyMetrics(metrics::Registry* registry, storage::StudyStore* store);

}  // namespace sprung::http

#endif  // SPRUNG_COORDINATOR_HTTP_COORDINATOR_METRICS_H_
