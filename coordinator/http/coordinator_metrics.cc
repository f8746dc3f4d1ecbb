#include "coordinator/http/coordinator_metrics.h"

#include <map>
#include <string>
#include <vector>

#include "coordinator/service/watch_reactors.h"

namespace sprung::http {

using metrics::MetricType;
using metrics::Sample;

std::function<void(double, bool)> WorkerCallObserver(metrics::Registry* registry) {
  // 1 ms to about 65 s: a small batch on an idle worker up to the default 60 s deadline.
  const auto buckets = metrics::ExponentialBuckets(0.001, 2.0, 17);
  const char* help = "Wall time of worker Evaluate calls (one batch each), by outcome";
  metrics::Histogram* ok =
      registry->AddHistogram("sprung_worker_call_seconds", help, buckets, {{"outcome", "ok"}});
  metrics::Histogram* error =
      registry->AddHistogram("sprung_worker_call_seconds", help, buckets, {{"outcome", "error"}});
  return [ok, error](double seconds, bool succeeded) {
    (succeeded ? ok : error)->Observe(seconds);
  };
}

void RegisterDispatchMetrics(metrics::Registry* registry,
                             const coordinator::GrpcEvaluator* evaluator) {
  using Stats = coordinator::GrpcEvaluator::Stats;
  auto one = [evaluator](int64_t Stats::*field) {
    return [evaluator, field] {
      return std::vector<Sample>{{{}, static_cast<double>(evaluator->GetStats().*field)}};
    };
  };
  registry->AddCallback("sprung_worker_calls_total", "Worker Evaluate calls started",
                        MetricType::kCounter, one(&Stats::calls));
  registry->AddCallback("sprung_worker_call_failures_total",
                        "Worker calls that failed (then retried, or reported to the study)",
                        MetricType::kCounter, one(&Stats::failures));
  registry->AddCallback("sprung_worker_call_retries_total",
                        "Batches sent again after a transient worker failure",
                        MetricType::kCounter, one(&Stats::retries));
  registry->AddCallback("sprung_dispatch_batches_in_flight", "Batches on a worker now",
                        MetricType::kGauge, one(&Stats::in_flight));
  registry->AddCallback("sprung_dispatch_batches_queued", "Batches waiting for a free worker",
                        MetricType::kGauge, one(&Stats::queued));
  registry->AddCallback(
      "sprung_worker_targets", "Worker targets configured, and those backing off after failures",
      MetricType::kGauge, [evaluator] {
        const Stats s = evaluator->GetStats();
        return std::vector<Sample>{
            {{{"state", "configured"}}, static_cast<double>(s.targets)},
            {{{"state", "backing_off"}}, static_cast<double>(s.targets_backing_off)}};
      });
}

void RegisterStudyMetrics(metrics::Registry* registry, storage::StudyStore* store) {
  registry->AddCallback("sprung_studies", "Stored studies by state", MetricType::kGauge, [store] {
    std::vector<Sample> out;
    auto studies = store->ListStudies("");
    if (!studies.ok()) return out;  // the database is away: no samples rather than zeros
    std::map<storage::StudyState, int> count;
    for (const auto& s : *studies) ++count[s.state];
    for (auto state : {storage::StudyState::kPending, storage::StudyState::kRunning,
                       storage::StudyState::kWaiting, storage::StudyState::kCompleted,
                       storage::StudyState::kFailed, storage::StudyState::kCancelled}) {
      out.push_back({{{"state", storage::StudyStateName(state)}}, static_cast<double>(count[state])});
    }
    return out;
  });
  registry->AddCallback("sprung_watchers", "WatchStudy streams open now", MetricType::kGauge, [] {
    return std::vector<Sample>{{{}, static_cast<double>(coordinator::ActiveWatchStreams())}};
  });
}

}  // namespace sprung::http
