// The one place absl::Status becomes grpc::Status (server side) and back (client side).
// Both use the canonical code space, so codes map one to one and messages pass unchanged.
// Pure functions; thread-safe.
#ifndef SPRUNG_WORKER_SERVICE_GRPC_STATUS_H_
#define SPRUNG_WORKER_SERVICE_GRPC_STATUS_H_

#include "absl/status/status.h"
#include "grpcpp/support/status.h"

namespace sprung::worker {

// For handlers: every service method finishes with ToGrpcStatus(its absl::Status).
grpc::Status ToGrpcStatus(const absl::Status& status);

// For clients: turns a failed call into an absl::Status with the same code and message.
absl::Status FromGrpcStatus(const grpc::Status& status);

}  // namespace sprung::worker

#endif  // SPRUNG_WORKER_SERVICE_GRPC_STATUS_H_
