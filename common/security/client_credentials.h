// What a command-line client dials with: TLS settings and bearer token from the environment
// (SPRUNG_TLS_CA, SPRUNG_TLS_CERT, SPRUNG_TLS_KEY, SPRUNG_TLS_SERVER_NAME, SPRUNG_TOKEN_FILE or
// SPRUNG_TOKEN). A bad setting is kept in `setup` for every call to return, and never
// silently downgrades to plaintext: the channel then points nowhere.
#ifndef SPRUNG_COMMON_SECURITY_CLIENT_CREDENTIALS_H_
#define SPRUNG_COMMON_SECURITY_CLIENT_CREDENTIALS_H_

#include <memory>
#include <string>

#include "absl/status/status.h"
#include "common/security/tls.h"
#include "grpcpp/channel.h"

namespace sprung::security {

// TLS from `files` plus, when `token` is not empty, "authorization: Bearer <token>" on every
// call of the channel. INVALID_ARGUMENT naming `token_setting` for a token without TLS (gRPC
// sends call credentials only over TLS; refusing here says why instead of failing later).
absl::StatusOr<ClientTransport> MakeAuthenticatedClientTransport(
    const ClientTlsFiles& files, const std::string& token, const std::string& token_setting,
    const TlsSettingNames& names = {});

struct ClientCredentials {
  absl::Status setup;
  std::shared_ptr<grpc::Channel> channel;
};

// A channel to `target` with the environment's credentials; `arguments` are merged in (message
// size limits and the like).
ClientCredentials ClientChannelFromEnvironment(const std::string& target,
                                               grpc::ChannelArguments arguments = {});

}  // namespace sprung::security

#endif  // SPRUNG_COMMON_SECURITY_CLIENT_CREDENTIALS_H_
