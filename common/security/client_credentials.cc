#include "common/security/client_credentials.h"

#include "absl/strings/str_cat.h"
#include "common/security/bearer_tokens.h"
#include "grpcpp/create_channel.h"

namespace sprung::security {

absl::StatusOr<ClientTransport> MakeAuthenticatedClientTransport(
    const ClientTlsFiles& files, const std::string& token, const std::string& token_setting,
    const TlsSettingNames& names) {
  absl::StatusOr<ClientTransport> transport = MakeClientTransport(files, names);
  if (!transport.ok() || token.empty()) return transport;
  if (!transport->tls) {
    return absl::InvalidArgumentError(absl::StrCat(
        token_setting, ": a bearer token is sent only over TLS: give ", names.ca, " too"));
  }
  transport->credentials = grpc::CompositeChannelCredentials(
      transport->credentials, grpc::AccessTokenCredentials(token));
  return transport;
}

ClientCredentials ClientChannelFromEnvironment(const std::string& target,
                                               grpc::ChannelArguments arguments) {
  ClientCredentials out;
  const ClientTlsFiles files = ClientTlsFilesFromEnvironment();
  absl::StatusOr<std::string> token = ClientTokenFromEnvironment();
  absl::StatusOr<ClientTransport> transport =
      token.ok() ? MakeAuthenticatedClientTransport(files, *token, "SPRUNG_TOKEN",
                                                   EnvironmentSettingNames())
                 : absl::StatusOr<ClientTransport>(token.status());
  if (!transport.ok()) {
    out.setup = transport.status();
    // Calls return `setup` before using the channel; plaintext is never tried instead.
    out.channel = grpc::CreateChannel("unix:/nonexistent", grpc::InsecureChannelCredentials());
    return out;
  }
  if (!files.server_name.empty()) arguments.SetSslTargetNameOverride(files.server_name);
  out.channel = grpc::CreateCustomChannel(target, transport->credentials, arguments);
  return out;
}

}  // namespace sprung::security
