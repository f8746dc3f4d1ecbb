#include "common/security/client_credentials.h"

#include "common/security/bearer_tokens.h"
#include "grpcpp/create_channel.h"

namespace sprung::security {

ClientCredentials ClientChannelFromEnvironment(const std::string& target,
                                               grpc::ChannelArguments arguments) {
  ClientCredentials out;
  const ClientTlsFiles files = ClientTlsFilesFromEnvironment();
  auto transport = MakeClientTransport(files, EnvironmentSettingNames());
  auto token = ClientTokenFromEnvironment();
  if (!transport.ok()) out.setup = transport.status();
  if (!token.ok() && out.setup.ok()) out.setup = token.status();
  if (token.ok()) out.token = *token;
  if (!out.setup.ok()) {
    // Calls return `setup` before using the channel; plaintext is never tried instead.
    out.channel = grpc::CreateChannel("unix:/nonexistent", grpc::InsecureChannelCredentials());
    return out;
  }
  if (!files.server_name.empty()) arguments.SetSslTargetNameOverride(files.server_name);
  out.channel = grpc::CreateCustomChannel(target, transport->credentials, arguments);
  return out;
}

}  // namespace sprung::security
