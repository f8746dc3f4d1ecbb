#include "common/security/security_flags.h"

#include "common/security/client_credentials.h"
#include "common/security/secret_file.h"
#include "common/security/token_auth.h"
#include "common/status_macros.h"

namespace sprung::security {

void ServerSecurityFlags::Register(CLI::App& app) {
  app.add_option("--tls-cert", tls.cert_file, "PEM certificate chain: serve TLS only");
  app.add_option("--tls-key", tls.key_file, "PEM private key of --tls-cert");
  app.add_option("--tls-client-ca", tls.client_ca_file,
                 "PEM CA: accept only clients with a certificate it signed (mutual TLS)");
  app.add_option("--token-file", token_file,
                 "accept only calls bearing a token of this file ('<owner> <token>' lines; "
                 "needs TLS)");
}

absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> ServerSecurityFlags::Credentials() const {
  std::shared_ptr<const TokenTable> tokens;
  if (!token_file.empty()) {
    SPRUNG_ASSIGN_OR_RETURN(TokenTable table, TokenTable::Load(token_file, "--token-file"));
    tokens = std::make_shared<const TokenTable>(std::move(table));
  }
  const TlsSettingNames names{"--tls-cert", "--tls-key", "--tls-client-ca"};
  return MakeAuthenticatedServerCredentials(tls, std::move(tokens), "--token-file", names);
}

void WorkerClientFlags::Register(CLI::App& app) {
  app.add_option("--worker-tls-ca", tls.ca_file, "PEM CA that signed the workers' certificates");
  app.add_option("--worker-tls-cert", tls.cert_file,
                 "PEM certificate presented to workers (mutual TLS)");
  app.add_option("--worker-tls-key", tls.key_file, "PEM private key of --worker-tls-cert");
  app.add_option("--worker-token-file", token_file,
                 "file holding the bearer token sent to workers (needs --worker-tls-ca)");
}

absl::StatusOr<std::shared_ptr<grpc::ChannelCredentials>> WorkerClientFlags::Credentials() const {
  std::string token;
  if (!token_file.empty()) {
    SPRUNG_ASSIGN_OR_RETURN(token, ReadSecretLine(token_file, "--worker-token-file"));
  }
  const TlsSettingNames names{"--worker-tls-cert", "--worker-tls-key", "--worker-tls-ca"};
  SPRUNG_ASSIGN_OR_RETURN(ClientTransport transport,
                          MakeAuthenticatedClientTransport(tls, token, "--worker-token-file", names));
  return transport.credentials;
}

}  // namespace sprung::security
