#include <filesystem>
#include <memory>
#include <string>

#include "common/security/bearer_tokens.h"
#include "common/security/client_credentials.h"
#include "common/security/tls.h"
#include "common/security/token_auth.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "grpcpp/grpcpp.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/support/test_certificates.h"

namespace sprung::security {
namespace {

using ::testing::HasSubstr;

ServerTlsFiles Server(std::string cert, std::string key, std::string client_ca = "") {
  ServerTlsFiles files;
  files.cert_file = std::move(cert);
  files.key_file = std::move(key);
  files.client_ca_file = std::move(client_ca);
  return files;
}

ClientTlsFiles Client(std::string ca, std::string cert = "", std::string key = "",
                      std::string server_name = "") {
  ClientTlsFiles files;
  files.ca_file = std::move(ca);
  files.cert_file = std::move(cert);
  files.key_file = std::move(key);
  files.server_name = std::move(server_name);
  return files;
}

std::multimap<grpc::string_ref, grpc::string_ref> Header(const std::string& value) {
  static std::string stored;
  stored = value;
  return {{kAuthorizationKey, stored}};
}

TEST(TokenTable, ParsesOwnersAndTokensSkippingCommentsAndBlankLines) {
  auto table = TokenTable::Parse(
      "# team tokens\n\nalice  0123456789abcdef0123\n bob\tfedcba9876543210fedc \n", "--tokens");
  ASSERT_TRUE(table.ok()) << table.status();
  EXPECT_EQ(table->size(), 2u);
  EXPECT_EQ(*table->Authenticate(Header("Bearer 0123456789abcdef0123")), "alice");
  EXPECT_EQ(*table->Authenticate(Header("bearer fedcba9876543210fedc")), "bob");
}

TEST(TokenTable, RefusesMalformedLinesNamingTheLine) {
  auto three_fields = TokenTable::Parse("alice 0123456789abcdef extra\n", "--token-file");
  EXPECT_EQ(three_fields.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(three_fields.status().message()), HasSubstr("--token-file: line 1"));

  auto short_token = TokenTable::Parse("# x\nalice short\n", "--token-file");
  EXPECT_THAT(std::string(short_token.status().message()), HasSubstr("line 2"));
  EXPECT_THAT(std::string(short_token.status().message()), HasSubstr("shorter than 16"));

  auto repeated = TokenTable::Parse("a 0123456789abcdef\nb 0123456789abcdef\n", "t");
  EXPECT_THAT(std::string(repeated.status().message()), HasSubstr("repeats the token of 'a'"));

  auto bad_owner = TokenTable::Parse("al'ice 0123456789abcdef\n", "t");
  EXPECT_THAT(std::string(bad_owner.status().message()), HasSubstr("owner 'al'ice'"));

  EXPECT_THAT(std::string(TokenTable::Parse("# nothing\n", "t").status().message()),
              HasSubstr("no tokens"));
}

TEST(TokenTable, RefusesMissingWrongSchemeAndUnknownTokensWithoutEchoingThem) {
  auto table = TokenTable::Parse("alice 0123456789abcdef0123\n", "t");
  ASSERT_TRUE(table.ok());
  EXPECT_EQ(table->Authenticate({}).status().code(), absl::StatusCode::kUnauthenticated);
  EXPECT_EQ(table->Authenticate(Header("Basic YWxpY2U6")).status().code(),
            absl::StatusCode::kUnauthenticated);
  auto unknown = table->Authenticate(Header("Bearer 0123456789abcdef0124"));
  EXPECT_EQ(unknown.status().code(), absl::StatusCode::kUnauthenticated);
  EXPECT_EQ(std::string(unknown.status().message()).find("0124"), std::string::npos);
  // A prefix of a valid token is not that token.
  EXPECT_FALSE(table->Authenticate(Header("Bearer 0123456789abcdef012")).ok());
}

TEST(TlsSettings, RefusesIncompletePairsAndUnreadableFilesNamingTheSetting) {
  auto cert_only = MakeServerCredentials(Server("/nonexistent.pem", ""));
  EXPECT_THAT(std::string(cert_only.status().message()), HasSubstr("--tls-key"));
  auto missing = MakeServerCredentials(Server("/nonexistent.pem", "/x.key"));
  EXPECT_THAT(std::string(missing.status().message()),
              HasSubstr("--tls-cert: cannot read '/nonexistent.pem'"));
  auto ca_without_tls = MakeServerCredentials(Server("", "", "/ca.pem"));
  EXPECT_THAT(std::string(ca_without_tls.status().message()), HasSubstr("need TLS"));
  auto client_cert_without_ca =
      MakeClientTransport(Client("", "/c.pem", "/c.key"), EnvironmentSettingNames());
  EXPECT_THAT(std::string(client_cert_without_ca.status().message()),
              HasSubstr("SPRUNG_TLS_CERT: a client certificate needs TLS"));
}

// Answers every health check SERVING: a real service for the handshake tests to reach.
// Also records who called and whether the token was still visible to the handler.
class AlwaysServing : public grpc::health::v1::Health::Service {
 public:
  grpc::Status Check(grpc::ServerContext* context, const grpc::health::v1::HealthCheckRequest*,
                     grpc::health::v1::HealthCheckResponse* response) override {
    last_owner = AuthenticatedOwner(*context);
    token_visible = context->client_metadata().count(kAuthorizationKey) > 0;
    response->set_status(grpc::health::v1::HealthCheckResponse::SERVING);
    return grpc::Status::OK;
  }
  std::string last_owner;
  bool token_visible = false;
};

// A real gRPC server on loopback with the credentials under test.
class TlsHandshake : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto pki = testing::MakeTestPki();
    ASSERT_TRUE(pki.ok()) << pki.status();
    pki_ = new testing::TestPki(*pki);
  }
  static void TearDownTestSuite() {
    if (pki_ != nullptr) std::filesystem::remove_all(pki_->dir);
    delete pki_;
    pki_ = nullptr;
  }

  void Serve(const ServerTlsFiles& files, std::shared_ptr<const TokenTable> tokens = nullptr) {
    auto creds = MakeAuthenticatedServerCredentials(files, std::move(tokens));
    ASSERT_TRUE(creds.ok()) << creds.status();
    grpc::ServerBuilder builder;
    builder.AddListeningPort("127.0.0.1:0", *creds, &port_);
    builder.RegisterService(&service_);
    server_ = builder.BuildAndStart();
    ASSERT_NE(server_, nullptr);
  }

  // OK when a health check completes over a channel built from `files`.
  grpc::Status Check(const ClientTlsFiles& files, const std::string& host = "localhost",
                     const std::string& token = "") {
    auto transport = MakeAuthenticatedClientTransport(files, token, "token");
    if (!transport.ok()) return grpc::Status(grpc::StatusCode::INTERNAL, "bad client files");
    auto channel = grpc::CreateCustomChannel(host + ":" + std::to_string(port_),
                                             transport->credentials, transport->arguments);
    auto stub = grpc::health::v1::Health::NewStub(channel);
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    grpc::health::v1::HealthCheckResponse response;
    return stub->Check(&ctx, grpc::health::v1::HealthCheckRequest(), &response);
  }

  static testing::TestPki* pki_;
  AlwaysServing service_;
  int port_ = 0;
  std::unique_ptr<grpc::Server> server_;
};

testing::TestPki* TlsHandshake::pki_ = nullptr;

TEST_F(TlsHandshake, ServerTlsAcceptsClientsTrustingItsCaAndRefusesPlaintext) {
  Serve(Server(pki_->server_cert, pki_->server_key));
  EXPECT_TRUE(Check(Client(pki_->ca_cert)).ok());
  EXPECT_EQ(Check(Client("")).error_code(), grpc::StatusCode::UNAVAILABLE);
  // A client trusting another CA refuses the server.
  EXPECT_EQ(Check(Client(pki_->stranger_cert)).error_code(), grpc::StatusCode::UNAVAILABLE);
  // Dialled by IP, the name override (or the IP SAN) must match.
  EXPECT_TRUE(Check(Client(pki_->ca_cert, "", "", "localhost"), "127.0.0.1").ok());
}

TEST_F(TlsHandshake, MutualTlsAcceptsOnlyClientCertificatesFromTheGivenCa) {
  Serve(Server(pki_->server_cert, pki_->server_key, pki_->ca_cert));
  EXPECT_TRUE(Check(Client(pki_->ca_cert, pki_->client_cert, pki_->client_key)).ok());
  EXPECT_EQ(Check(Client(pki_->ca_cert)).error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_EQ(Check(Client(pki_->ca_cert, pki_->stranger_cert, pki_->stranger_key)).error_code(),
            grpc::StatusCode::UNAVAILABLE);
}

TEST_F(TlsHandshake, TokenCheckedBeforeAnyHandlerNamesTheOwnerAndHidesTheToken) {
  auto tokens = TokenTable::Parse("alice 0123456789abcdef0123\n", "t");
  ASSERT_TRUE(tokens.ok());
  Serve(Server(pki_->server_cert, pki_->server_key),
        std::make_shared<const TokenTable>(*tokens));
  EXPECT_TRUE(Check(Client(pki_->ca_cert), "localhost", "0123456789abcdef0123").ok());
  EXPECT_EQ(service_.last_owner, "alice");
  EXPECT_FALSE(service_.token_visible);
  service_.last_owner = "";
  EXPECT_EQ(Check(Client(pki_->ca_cert)).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(Check(Client(pki_->ca_cert), "localhost", "0123456789abcdef0124").error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(service_.last_owner, "") << "a refused call reached the handler";
}

TEST(TokenSettings, TokensWithoutTlsAreRefusedOnBothSides) {
  auto tokens = TokenTable::Parse("alice 0123456789abcdef0123\n", "t");
  ASSERT_TRUE(tokens.ok());
  auto server = MakeAuthenticatedServerCredentials(
      Server("", ""), std::make_shared<const TokenTable>(*tokens), "--token-file");
  EXPECT_THAT(std::string(server.status().message()),
              HasSubstr("--token-file: bearer tokens are accepted only over TLS"));
  auto client = MakeAuthenticatedClientTransport(Client(""), "0123456789abcdef0123",
                                                 "SPRUNG_TOKEN", EnvironmentSettingNames());
  EXPECT_THAT(std::string(client.status().message()),
              HasSubstr("SPRUNG_TOKEN: a bearer token is sent only over TLS: give SPRUNG_TLS_CA"));
}

}  // namespace
}  // namespace sprung::security
