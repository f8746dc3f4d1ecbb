// grpc.health.v1 Check from tests: is a server (or one of its services) SERVING?
// Thread-safe.
#ifndef SPRUNG_TESTS_SUPPORT_HEALTH_CLIENT_H_
#define SPRUNG_TESTS_SUPPORT_HEALTH_CLIENT_H_

#include <string>

#include "absl/status/statusor.h"
#include "absl/time/time.h"

namespace sprung::testing {

// The serving status name ("SERVING", "NOT_SERVING", ...) of `service` ("" for the whole
// server) at `target`. The gRPC error (e.g. NOT_FOUND for an unknown service) otherwise.
absl::StatusOr<std::string> CheckHealth(const std::string& target, const std::string& service,
                                        absl::Duration deadline);

}  // namespace sprung::testing

#endif  // SPRUNG_TESTS_SUPPORT_HEALTH_CLIENT_H_
