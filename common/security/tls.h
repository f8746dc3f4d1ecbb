// TLS for Sprung's gRPC ports. A server with a certificate serves TLS only; with a client CA it
// also demands and verifies client certificates (mutual TLS: workers that accept only the
// coordinator). A client with a CA file verifies the server against it, and presents its own
// certificate when one is given. Without files both sides fall back to plaintext, which is
// meant for loopback and for networks that already encrypt (a service mesh).
#ifndef SPRUNG_COMMON_SECURITY_TLS_H_
#define SPRUNG_COMMON_SECURITY_TLS_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "grpcpp/security/credentials.h"
#include "grpcpp/security/server_credentials.h"
#include "grpcpp/support/channel_arguments.h"

namespace sprung::security {

struct ServerTlsFiles {
  std::string cert_file;       // PEM certificate chain; empty: plaintext
  std::string key_file;        // PEM private key
  std::string client_ca_file;  // PEM CA; when set, clients must present a certificate it signed
};

struct ClientTlsFiles {
  std::string ca_file;      // PEM CA that signed the server's certificate; empty: plaintext
  std::string cert_file;    // optional client certificate (mutual TLS)
  std::string key_file;     // its key
  std::string server_name;  // expected name in the server certificate when it differs from
                            // the dialled host (e.g. dialling an IP address)
};

// Flag names used in error messages, so a server says "--tls-key" and a client
// "SPRUNG_TLS_KEY" about the same mistake.
struct TlsSettingNames {
  std::string cert = "--tls-cert";
  std::string key = "--tls-key";
  std::string ca = "--tls-ca";
};

// INVALID_ARGUMENT naming the setting when a file is unreadable or a pair is incomplete.
absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> MakeServerCredentials(
    const ServerTlsFiles& files, const TlsSettingNames& names = {});

struct ClientTransport {
  std::shared_ptr<grpc::ChannelCredentials> credentials;
  grpc::ChannelArguments arguments;  // carries the server-name override, if any
  bool tls = false;
};

absl::StatusOr<ClientTransport> MakeClientTransport(const ClientTlsFiles& files,
                                                    const TlsSettingNames& names = {});

// ClientTlsFiles from SPRUNG_TLS_CA, SPRUNG_TLS_CERT, SPRUNG_TLS_KEY, SPRUNG_TLS_SERVER_NAME.
ClientTlsFiles ClientTlsFilesFromEnvironment();
TlsSettingNames EnvironmentSettingNames();

}  // namespace sprung::security

#endif  // SPRUNG_COMMON_SECURITY_TLS_H_
