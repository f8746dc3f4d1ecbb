// A throw-away PKI for TLS tests, made with the openssl command in a fresh temporary directory:
// a CA, a server certificate for localhost / 127.0.0.1, a client certificate signed by the CA
// (the coordinator's, for mutual TLS) and a client certificate from an unrelated CA (a stranger
// the server must refuse). EC P-256 keys, valid for two days.
#ifndef SPRUNG_TESTS_SUPPORT_TEST_CERTIFICATES_H_
#define SPRUNG_TESTS_SUPPORT_TEST_CERTIFICATES_H_

#include <string>

#include "absl/status/statusor.h"

namespace sprung::testing {

struct TestPki {
  std::string dir;
  std::string ca_cert;        // paths of PEM files
  std::string server_cert;
  std::string server_key;
  std::string client_cert;    // signed by ca_cert
  std::string client_key;
  std::string stranger_cert;  // signed by another CA
  std::string stranger_key;
};

absl::StatusOr<TestPki> MakeTestPki();

}  // namespace sprung::testing

#endif  // SPRUNG_TESTS_SUPPORT_TEST_CERTIFICATES_H_
