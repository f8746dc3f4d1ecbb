// GrpcEvaluator: evaluates candidates on a pool of sprung-worker processes over gRPC.
//
// Targets are a static list ("host:port,host:port", one channel each) or one pool target that
// gRPC resolves to many addresses and balances with the round_robin policy: a DNS name
// ("dns:///worker:7071", so a Kubernetes headless Service or `docker compose --scale
// worker=N` spreads calls over every address) or an address list ("ipv4:10.0.0.1:7071,..."). Work is split into
// batches; each target has a bound on the batches in flight; every call has a deadline; a batch
// that fails with UNAVAILABLE or DEADLINE_EXCEEDED is sent again (to the least loaded healthy
// target) and the failing target backs off exponentially. Several studies share the pool: their
// queued batches are served round-robin, so a large study cannot starve a small one.
//
// Thread-safe. Calls use the gRPC callback API; no gRPC thread ever blocks here.
#ifndef SPRUNG_COORDINATOR_DISPATCH_GRPC_GRPC_EVALUATOR_H_
#define SPRUNG_COORDINATOR_DISPATCH_GRPC_GRPC_EVALUATOR_H_

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "coordinator/dispatch/evaluator.h"
#include "grpcpp/security/credentials.h"

namespace sprung::coordinator {

struct GrpcEvaluatorOptions {
  // "host:port" entries, or a single "dns:///host:port". Required.
  std::vector<std::string> targets;
  // Batches in flight per static target. A worker evaluates a batch on all its cores, so 2
  // keeps it busy while the next batch travels.
  int max_in_flight_per_target = 2;
  // For a dns:/// target, which stands for an unknown number of workers.
  int max_in_flight_dns = 16;
  // Deadline of one Evaluate call; a hung worker costs at most this much before its batch
  // goes elsewhere.
  std::chrono::milliseconds call_deadline{60000};
  // Back-off of a failing target: initial, doubled per consecutive failure, capped.
  std::chrono::milliseconds backoff_initial{100};
  std::chrono::milliseconds backoff_max{5000};
  // After this long with work queued and no target able to take it, callers are told the pool
  // is unreachable (on_waiting).
  std::chrono::milliseconds waiting_after{2000};
  int max_message_bytes = 64 << 20;
  // Insecure when null.
  std::shared_ptr<grpc::ChannelCredentials> credentials;
  // Told when a worker call ends, with its wall time in seconds and whether it succeeded (for
  // metrics). Runs on a gRPC thread with no lock held: must be cheap and thread-safe. May be
  // empty.
  std::function<void(double seconds, bool ok)> on_call_done;

  // INVALID_ARGUMENT naming the field.
  absl::Status Validate() const;
};

class GrpcEvaluator : public Evaluator {
 public:
  static absl::StatusOr<std::unique_ptr<GrpcEvaluator>> Create(GrpcEvaluatorOptions options);
  ~GrpcEvaluator() override;

  absl::StatusOr<std::vector<Outcome>> Evaluate(const EvaluationJob& job,
                                                const std::vector<sim::Candidate>& candidates,
                                                const EvaluateControl& control) override;

  struct Stats {
    int64_t calls = 0;
    int64_t retries = 0;
    int64_t failures = 0;  // calls that failed (then retried or reported)
    int64_t in_flight = 0;      // batches on a worker now
    int64_t queued = 0;         // batches waiting for a worker now
    int64_t targets = 0;        // configured worker targets
    int64_t targets_backing_off = 0;  // of them, failing and not tried again yet
  };
  Stats GetStats() const;

  class Impl;

 private:
  explicit GrpcEvaluator(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// True for "dns:", "ipv4:" and "ipv6:" targets, which stand for a balanced pool.
bool IsPoolTarget(const std::string& target);

// Splits "a:1,b:2" into targets (trimming blanks, dropping empty entries). A pool target
// ("dns:...", "ipv4:a:1,b:2") is kept whole.
std::vector<std::string> ParseTargets(const std::string& list);

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_DISPATCH_GRPC_GRPC_EVALUATOR_H_
