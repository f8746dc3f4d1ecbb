#include "tests/support/test_certificates.h"

#include <stdlib.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"

namespace sprung::testing {
namespace {

absl::Status Run(const std::string& dir, const std::string& command) {
  const std::string full = absl::StrCat("cd '", dir, "' && ", command, " >>openssl.log 2>&1");
  if (std::system(full.c_str()) != 0) {
    return absl::InternalError(absl::StrCat("openssl failed (see ", dir, "/openssl.log): ", command));
  }
  return absl::OkStatus();
}

constexpr char kKey[] = "-newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes";

absl::Status MakeCa(const std::string& dir, const std::string& stem, const std::string& name) {
  return Run(dir, absl::StrCat("openssl req -x509 ", kKey, " -days 2 -subj '/CN=", name,
                               "' -keyout ", stem, ".key -out ", stem, ".pem"));
}

// A leaf certificate `stem` signed by the CA `ca`, with the extensions in `ext`.
absl::Status MakeLeaf(const std::string& dir, const std::string& stem, const std::string& ca,
                      const std::string& name, const std::string& ext) {
  {
    std::ofstream out(absl::StrCat(dir, "/", stem, ".ext"));
    out << ext;
  }
  SPRUNG_RETURN_IF_ERROR(Run(dir, absl::StrCat("openssl req ", kKey, " -subj '/CN=", name,
                                               "' -keyout ", stem, ".key -out ", stem, ".csr")));
  return Run(dir, absl::StrCat("openssl x509 -req -in ", stem, ".csr -CA ", ca, ".pem -CAkey ",
                               ca, ".key -CAcreateserial -days 2 -extfile ", stem, ".ext -out ",
                               stem, ".pem"));
}

}  // namespace

absl::StatusOr<TestPki> MakeTestPki() {
  std::string pattern = "/tmp/sprung-pki-XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) return absl::InternalError("mkdtemp failed");
  TestPki pki;
  pki.dir = pattern;
  const std::string& d = pki.dir;
  const std::string leaf = "basicConstraints=CA:FALSE\nkeyUsage=digitalSignature\n";
  absl::Status s = MakeCa(d, "ca", "Sprung test CA");
  if (s.ok()) s = MakeCa(d, "other-ca", "Some other CA");
  if (s.ok()) {
    s = MakeLeaf(d, "server", "ca", "localhost",
                 leaf + "extendedKeyUsage=serverAuth\nsubjectAltName=DNS:localhost,IP:127.0.0.1\n");
  }
  if (s.ok()) {
    s = MakeLeaf(d, "client", "ca", "sprung-coordinator", leaf + "extendedKeyUsage=clientAuth\n");
  }
  if (s.ok()) {
    s = MakeLeaf(d, "stranger", "other-ca", "stranger", leaf + "extendedKeyUsage=clientAuth\n");
  }
  if (!s.ok()) return s;
  pki.ca_cert = d + "/ca.pem";
  pki.server_cert = d + "/server.pem";
  pki.server_key = d + "/server.key";
  pki.client_cert = d + "/client.pem";
  pki.client_key = d + "/client.key";
  pki.stranger_cert = d + "/stranger.pem";
  pki.stranger_key = d + "/stranger.key";
  return pki;
}

}  // namespace sprung::testing
