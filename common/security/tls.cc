#include "common/security/tls.h"

#include <cstdlib>

#include "absl/strings/str_cat.h"
#include "common/security/secret_file.h"
#include "common/status_macros.h"

namespace sprung::security {
namespace {

std::string EnvOrEmpty(const char* name) {
  const char* value = std::getenv(name);
  return value == nullptr ? std::string() : std::string(value);
}

absl::Status RequirePair(const std::string& cert, const std::string& key,
                         const TlsSettingNames& names) {
  if (cert.empty() != key.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(
        cert.empty() ? names.cert : names.key, ": required together with ",
        cert.empty() ? names.key : names.cert));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> MakeServerCredentials(
    const ServerTlsFiles& files, const TlsSettingNames& names) {
  SPRUNG_RETURN_IF_ERROR(RequirePair(files.cert_file, files.key_file, names));
  if (files.cert_file.empty()) {
    if (!files.client_ca_file.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat(names.ca, ": client certificates need TLS: give ", names.cert, " and ",
                       names.key, " too"));
    }
    return grpc::InsecureServerCredentials();
  }
  grpc::SslServerCredentialsOptions options;
  grpc::SslServerCredentialsOptions::PemKeyCertPair pair;
  SPRUNG_ASSIGN_OR_RETURN(pair.cert_chain, ReadSecretFile(files.cert_file, names.cert));
  SPRUNG_ASSIGN_OR_RETURN(pair.private_key, ReadSecretFile(files.key_file, names.key));
  options.pem_key_cert_pairs.push_back(std::move(pair));
  if (!files.client_ca_file.empty()) {
    SPRUNG_ASSIGN_OR_RETURN(options.pem_root_certs,
                            ReadSecretFile(files.client_ca_file, names.ca));
    options.client_certificate_request =
        GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY;
  }
  return grpc::SslServerCredentials(options);
}

absl::StatusOr<ClientTransport> MakeClientTransport(const ClientTlsFiles& files,
                                                    const TlsSettingNames& names) {
  SPRUNG_RETURN_IF_ERROR(RequirePair(files.cert_file, files.key_file, names));
  ClientTransport transport;
  if (files.ca_file.empty()) {
    if (!files.cert_file.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat(names.cert, ": a client certificate needs TLS: give ", names.ca, " too"));
    }
    transport.credentials = grpc::InsecureChannelCredentials();
    return transport;
  }
  grpc::SslCredentialsOptions options;
  SPRUNG_ASSIGN_OR_RETURN(options.pem_root_certs, ReadSecretFile(files.ca_file, names.ca));
  if (!files.cert_file.empty()) {
    SPRUNG_ASSIGN_OR_RETURN(options.pem_cert_chain, ReadSecretFile(files.cert_file, names.cert));
    SPRUNG_ASSIGN_OR_RETURN(options.pem_private_key, ReadSecretFile(files.key_file, names.key));
  }
  transport.credentials = grpc::SslCredentials(options);
  if (!files.server_name.empty()) transport.arguments.SetSslTargetNameOverride(files.server_name);
  transport.tls = true;
  return transport;
}

ClientTlsFiles ClientTlsFilesFromEnvironment() {
  ClientTlsFiles files;
  files.ca_file = EnvOrEmpty("SPRUNG_TLS_CA");
  files.cert_file = EnvOrEmpty("SPRUNG_TLS_CERT");
  files.key_file = EnvOrEmpty("SPRUNG_TLS_KEY");
  files.server_name = EnvOrEmpty("SPRUNG_TLS_SERVER_NAME");
  return files;
}

TlsSettingNames EnvironmentSettingNames() {
  return TlsSettingNames{"SPRUNG_TLS_CERT", "SPRUNG_TLS_KEY", "SPRUNG_TLS_CA"};
}

}  // namespace sprung::security
