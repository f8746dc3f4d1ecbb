// Blocking calls to one sprung-worker, for the CLI. Every call carries a deadline; failures
// come back as absl::Status with gRPC's code (UNAVAILABLE, DEADLINE_EXCEEDED, ...) and a
// message naming the worker. Thread-compatible: one client per thread.
#ifndef SPRUNG_CLI_WORKER_CLIENT_H_
#define SPRUNG_CLI_WORKER_CLIENT_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "sprung/v1/simulator.grpc.pb.h"

namespace sprung::cli {

class WorkerClient {
 public:
  // `target` is anything grpc::CreateChannel accepts ("host:port", "dns:///host:port").
  // `max_message_mb` bounds the responses accepted (recorded series can be large).
  explicit WorkerClient(const std::string& target, int max_message_mb = 64);

  absl::StatusOr<v1::ListModelsResponse> ListModels(absl::Duration deadline);
  absl::StatusOr<v1::EvaluateResponse> Evaluate(const v1::EvaluateRequest& request,
                                                absl::Duration deadline);

 private:
  // Every call's deadline (credentials come from the environment, as for StudiesClient).
  void SetDeadline(grpc::ClientContext* context, absl::Duration deadline) const;
  absl::Status setup_;  // an unreadable CA or token file, returned by every call
  std::string target_;
  std::unique_ptr<v1::Simulator::Stub> stub_;
};

}  // namespace sprung::cli

#endif  // SPRUNG_CLI_WORKER_CLIENT_H_
