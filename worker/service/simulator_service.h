// The Simulator gRPC service (proto/sprung/v1/simulator.proto) on the callback API.
//
// gRPC's callback threads only convert and enqueue: preparing a request and simulating its
// candidates run on the service's own fixed thread pool, and the last candidate of a batch
// finishes the call from there. Candidates of one batch may run on different pool threads at
// once (a PreparedRequest is immutable and thread-safe); prepared requests are cached by
// request content, so a study's later batches skip Prepare. A cancelled call (client gone,
// deadline passed) stops simulating its remaining candidates.
//
// Thread-safe: gRPC calls the handlers from any thread. The service must outlive the server
// it is registered with; call Drain() after the server has shut down and before destroying
// the server, so no pool task touches a call that gRPC has released.
#ifndef SPRUNG_WORKER_SERVICE_SIMULATOR_SERVICE_H_
#define SPRUNG_WORKER_SERVICE_SIMULATOR_SERVICE_H_

#include <memory>
#include <string>

#include "absl/base/thread_annotations.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "sprung/v1/simulator.grpc.pb.h"
#include "worker/service/prepared_cache.h"
#include "worker/sim/evaluate.h"

namespace sprung::worker {

struct SimulatorServiceOptions {
  // Reported in every EvaluateResponse.worker so results can be traced to a process.
  std::string worker_name;
  // Pool threads that simulate; 0 means std::thread::hardware_concurrency(). More threads
  // than cores only adds context switches, since evaluation is CPU-bound.
  int threads = 0;
  // Per-candidate limits passed to sim::Prepare (duration, sample rate, samples).
  sim::Limits limits;
  // Prepared requests kept per request content (worker/service/prepared_cache.h), so batches
  // of one study skip Prepare after the first. max_entries = 0 disables the cache.
  PreparedCacheOptions prepared_cache;

  // Names the offending field, e.g. "threads: must be >= 0, got -1".
  absl::Status Validate() const;
};

class SimulatorService final : public v1::Simulator::CallbackService {
 public:
  // INVALID_ARGUMENT when `options` does not validate.
  static absl::StatusOr<std::unique_ptr<SimulatorService>> Create(
      const SimulatorServiceOptions& options);
  ~SimulatorService() override;  // drains the pool

  SimulatorService(const SimulatorService&) = delete;
  SimulatorService& operator=(const SimulatorService&) = delete;

  grpc::ServerUnaryReactor* Evaluate(grpc::CallbackServerContext* context,
                                     const v1::EvaluateRequest* request,
                                     v1::EvaluateResponse* response) override;
  grpc::ServerUnaryReactor* ListModels(grpc::CallbackServerContext* context,
                                       const v1::ListModelsRequest* request,
                                       v1::ListModelsResponse* response) override;

  // Blocks until every batch already accepted has finished. REQUIRES: no new calls arrive
  // (the server is shut down). Idempotent.
  void Drain();

  PreparedCacheStats prepared_cache_stats() const { return cache_.Stats(); }

  // Number of pool threads actually started.
  int threads() const { return threads_; }

  // Replaces the name reported in responses (the worker learns its port only after the
  // server is built, which is after the service is registered).
  void set_worker_name(std::string name) ABSL_LOCKS_EXCLUDED(name_mu_);

 private:
  struct Batch;
  class Pool;

  explicit SimulatorService(const SimulatorServiceOptions& options);
  void PrepareBatch(const std::shared_ptr<Batch>& batch);
  void RunCandidate(const std::shared_ptr<Batch>& batch, int index);

  std::string worker_name() const ABSL_LOCKS_EXCLUDED(name_mu_);

  const SimulatorServiceOptions options_;
  mutable absl::Mutex name_mu_;
  std::string worker_name_ ABSL_GUARDED_BY(name_mu_);
  const int threads_;
  const v1::ListModelsResponse catalogue_;  // built once: the catalogue is immutable
  PreparedCache cache_;
  std::unique_ptr<Pool> pool_;
};

}  // namespace sprung::worker

#endif  // SPRUNG_WORKER_SERVICE_SIMULATOR_SERVICE_H_
