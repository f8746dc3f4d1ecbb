#include "common/security/token_auth.h"

#include "absl/strings/str_cat.h"
#include "grpcpp/security/auth_context.h"

namespace sprung::security {

grpc::Status TokenAuthProcessor::Process(const InputMetadata& auth_metadata,
                                         grpc::AuthContext* context,
                                         OutputMetadata* consumed_auth_metadata,
                                         OutputMetadata* /*response_metadata*/) {
  absl::StatusOr<std::string> owner = tokens_->Authenticate(auth_metadata);
  if (!owner.ok()) {
    return grpc::Status(grpc::StatusCode::UNAUTHENTICATED, std::string(owner.status().message()));
  }
  context->AddProperty(kOwnerProperty, *owner);
  context->SetPeerIdentityPropertyName(kOwnerProperty);
  auto header = auth_metadata.find(kAuthorizationKey);
  consumed_auth_metadata->insert(std::make_pair(std::string(header->first.data(), header->first.size()),
                                                std::string(header->second.data(), header->second.size())));
  return grpc::Status::OK;
}

absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> MakeAuthenticatedServerCredentials(
    const ServerTlsFiles& files, std::shared_ptr<const TokenTable> tokens,
    const std::string& token_setting, const TlsSettingNames& names) {
  if (tokens != nullptr && files.cert_file.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(token_setting, ": bearer tokens are accepted only over TLS: give ",
                     names.cert, " and ", names.key, " too"));
  }
  absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> credentials =
      MakeServerCredentials(files, names);
  if (!credentials.ok() || tokens == nullptr) return credentials;
  (*credentials)->SetAuthMetadataProcessor(std::make_shared<TokenAuthProcessor>(std::move(tokens)));
  return credentials;
}

std::string AuthenticatedOwner(const grpc::ServerContextBase& context) {
  std::shared_ptr<const grpc::AuthContext> auth = context.auth_context();
  if (auth == nullptr) return "";
  std::vector<grpc::string_ref> values = auth->FindPropertyValues(kOwnerProperty);
  if (values.empty()) return "";
  return std::string(values.front().data(), values.front().size());
}

}  // namespace sprung::security
