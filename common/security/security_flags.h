// The security flags shared by sprung-worker and sprung-coordinator, registered on their
// CLI11 apps and turned into gRPC credentials:
//   server side  --tls-cert F --tls-key F [--tls-client-ca F] [--token-file F]
//   to workers   --worker-tls-ca F [--worker-tls-cert F --worker-tls-key F]
//                [--worker-token-file F]   (the coordinator's own token for the workers)
#ifndef SPRUNG_COMMON_SECURITY_SECURITY_FLAGS_H_
#define SPRUNG_COMMON_SECURITY_SECURITY_FLAGS_H_

#include <memory>
#include <string>

#include "CLI/CLI.hpp"
#include "absl/status/statusor.h"
#include "common/security/tls.h"
#include "grpcpp/security/credentials.h"
#include "grpcpp/security/server_credentials.h"

namespace sprung::security {

struct ServerSecurityFlags {
  ServerTlsFiles tls;
  std::string token_file;

  void Register(CLI::App& app);
  bool authenticates() const { return !token_file.empty(); }
  // INVALID_ARGUMENT naming the flag for unreadable files, incomplete pairs, bad token lines
  // or tokens without TLS.
  absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> Credentials() const;
};

struct WorkerClientFlags {
  ClientTlsFiles tls;
  std::string token_file;

  void Register(CLI::App& app);
  absl::StatusOr<std::shared_ptr<grpc::ChannelCredentials>> Credentials() const;
};

}  // namespace sprung::security

#endif  // SPRUNG_COMMON_SECURITY_SECURITY_FLAGS_H_
