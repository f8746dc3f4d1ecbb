// Bearer tokens enforced by gRPC itself: an AuthMetadataProcessor on a TLS server checks every
// call (every service, health and reflection included) before any handler runs, records the
// caller's owner name in the call's AuthContext and strips the token from the metadata, so no
// handler can log it. Tokens are accepted only over TLS: gRPC will not send call credentials
// over plaintext either, and a token in clear is a password in clear.
#ifndef SPRUNG_COMMON_SECURITY_TOKEN_AUTH_H_
#define SPRUNG_COMMON_SECURITY_TOKEN_AUTH_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "common/security/bearer_tokens.h"
#include "common/security/tls.h"
#include "grpcpp/security/auth_metadata_processor.h"
#include "grpcpp/server_context.h"

namespace sprung::security {

inline constexpr char kOwnerProperty[] = "sprung_owner";

class TokenAuthProcessor : public grpc::AuthMetadataProcessor {
 public:
  explicit TokenAuthProcessor(std::shared_ptr<const TokenTable> tokens)
      : tokens_(std::move(tokens)) {}
  // A table lookup: cheap enough to run on gRPC's own thread.
  bool IsBlocking() const override { return false; }
  grpc::Status Process(const InputMetadata& auth_metadata, grpc::AuthContext* context,
                       OutputMetadata* consumed_auth_metadata,
                       OutputMetadata* response_metadata) override;

 private:
  std::shared_ptr<const TokenTable> tokens_;
};

// Server credentials from TLS files, with `tokens` (may be null: no authentication) enforced
// on every call. INVALID_ARGUMENT naming `token_setting` when tokens are given without TLS.
absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> MakeAuthenticatedServerCredentials(
    const ServerTlsFiles& files, std::shared_ptr<const TokenTable> tokens,
    const std::string& token_setting = "--token-file", const TlsSettingNames& names = {});

// The owner the call authenticated as; empty when the server does not check tokens.
std::string AuthenticatedOwner(const grpc::ServerContextBase& context);

}  // namespace sprung::security

#endif  // SPRUNG_COMMON_SECURITY_TOKEN_AUTH_H_
