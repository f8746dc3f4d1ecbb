// Security end to end: TLS on every port, bearer tokens for clients, studies visible only to
// their owner, workers that accept only the coordinator (mutual TLS and a worker token), and
// secrets that never reach a log. Real PostgreSQL, two real TLS workers, the real coordinator.
#include <stdlib.h>

#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_replace.h"
#include "cli/client/proto_file.h"
#include "cli/client/studies_client.h"
#include "cli/worker_client.h"
#include "coordinator/http/view/http_fetch.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "storage/postgres/testing/local_postgres.h"
#include "tests/support/binaries.h"
#include "tests/support/coordinator_process.h"
#include "tests/support/sprung_cli.h"
#include "tests/support/test_certificates.h"
#include "tests/support/worker_process.h"

namespace sprung {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr char kAliceToken[] = "alice-3f9c2a7d81b64e05a9d1";
constexpr char kBobToken[] = "bob-7e21c94f0ab35d6e8c42";
constexpr char kWorkerToken[] = "coordinator-5b8e0d3a6f1c49d2";

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

// A small two-objective study that finishes in a second or two.
v1::StudySpec SmallStudy(const std::string& name) {
  v1::StudySpec out;
  absl::Status parsed = cli::ParseYamlOrJson(R"(
model: {topology: zdt1, parameters: {n: 3}}
variables:
  - {name: x1, lower: 0, upper: 1}
  - {name: x2, lower: 0, upper: 1}
  - {name: x3, lower: 0, upper: 1}
objectives:
  - {name: f1, metric: {output: f1, kind: value}}
  - {name: f2, metric: {output: f2, kind: value}}
algorithm: {nsga2: {population_size: 8, generations: 3}}
seed: 3
)",
                                         "small study", &out);
  EXPECT_TRUE(parsed.ok()) << parsed;
  out.set_name(name);
  return out;
}

// Sets the client environment the CLI and StudiesClient read, for one scope.
class ClientEnvironment {
 public:
  ClientEnvironment(const std::string& ca, const std::string& token, const std::string& cert = "",
                    const std::string& key = "") {
    Set("SPRUNG_TLS_CA", ca);
    Set("SPRUNG_TOKEN", token);
    Set("SPRUNG_TLS_CERT", cert);
    Set("SPRUNG_TLS_KEY", key);
    unsetenv("SPRUNG_TOKEN_FILE");
    unsetenv("SPRUNG_TLS_SERVER_NAME");
  }
  ~ClientEnvironment() {
    for (const char* name : {"SPRUNG_TLS_CA", "SPRUNG_TOKEN", "SPRUNG_TLS_CERT", "SPRUNG_TLS_KEY"}) {
      unsetenv(name);
    }
  }

 private:
  static void Set(const char* name, const std::string& value) {
    if (value.empty()) {
      unsetenv(name);
    } else {
      setenv(name, value.c_str(), 1);
    }
  }
};

class Secured : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto pki = testing::MakeTestPki();
    ASSERT_TRUE(pki.ok()) << pki.status();
    pki_ = new testing::TestPki(*pki);
    const std::string clients = pki_->dir + "/clients.tokens";
    WriteFile(clients, std::string("# owner token\nalice ") + kAliceToken + "\nbob " + kBobToken +
                           "\n");
    const std::string workers = pki_->dir + "/workers.tokens";
    WriteFile(workers, std::string("coordinator ") + kWorkerToken + "\n");
    WriteFile(pki_->dir + "/coordinator.token", std::string(kWorkerToken) + "\n");

    workers_ = new std::vector<std::unique_ptr<testing::WorkerProcess>>();
    for (int i = 0; i < 2; ++i) {
      testing::WorkerProcessOptions options;
      options.extra_args = {"--tls-cert",  pki_->server_cert, "--tls-key",    pki_->server_key,
                            "--tls-client-ca", pki_->ca_cert, "--token-file", workers};
      auto worker = testing::WorkerProcess::Start(options);
      ASSERT_TRUE(worker.ok()) << worker.status();
      workers_->push_back(std::move(*worker));
    }
    auto pg = pgtest::LocalPostgres::Shared();
    ASSERT_TRUE(pg.ok()) << pg.status();
    auto db = (*pg)->CreateUniqueDatabase("security");
    ASSERT_TRUE(db.ok()) << db.status();
    testing::CoordinatorProcessOptions options;
    options.db = *db;
    for (const auto& w : *workers_) options.workers.push_back(w->address());
    options.extra_args = {"--tls-cert",        pki_->server_cert,
                          "--tls-key",         pki_->server_key,
                          "--token-file",      clients,
                          "--worker-tls-ca",   pki_->ca_cert,
                          "--worker-tls-cert", pki_->client_cert,
                          "--worker-tls-key",  pki_->client_key,
                          "--worker-token-file", pki_->dir + "/coordinator.token",
                          "--http-listen",     "127.0.0.1:0"};
    auto coordinator = testing::CoordinatorProcess::Start(options);
    ASSERT_TRUE(coordinator.ok()) << coordinator.status();
    coordinator_ = coordinator->release();
    auto http = coordinator_->process().WaitForLine(R"(http on (\S+))", absl::Seconds(30));
    ASSERT_TRUE(http.ok()) << http.status();
    http_address_ = new std::string((*http)[1]);
  }

  static void TearDownTestSuite() {
    delete coordinator_;
    coordinator_ = nullptr;
    delete workers_;
    workers_ = nullptr;
    delete pki_;
    pki_ = nullptr;
  }

  static const std::string& address() { return coordinator_->address(); }
  static std::string* http_address_;

  // Alice's completed study, created once.
  static std::string AliceStudy() {
    static std::string id;
    if (!id.empty()) return id;
    ClientEnvironment env(pki_->ca_cert, kAliceToken);
    cli::StudiesClient client(address());
    auto study = client.Create(SmallStudy("alice's study"));
    EXPECT_TRUE(study.ok()) << study.status();
    if (!study.ok()) return "";
    auto events = client.Watch(study->id(), absl::Minutes(2));
    EXPECT_TRUE(events.ok()) << events.status();
    if (events.ok() && !events->empty()) {
      EXPECT_EQ(events->back().state(), v1::COMPLETED) << events->back().message();
    }
    id = study->id();
    return id;
  }

  static testing::TestPki* pki_;
  static std::vector<std::unique_ptr<testing::WorkerProcess>>* workers_;
  static testing::CoordinatorProcess* coordinator_;
};

testing::TestPki* Secured::pki_ = nullptr;
std::vector<std::unique_ptr<testing::WorkerProcess>>* Secured::workers_ = nullptr;
testing::CoordinatorProcess* Secured::coordinator_ = nullptr;
std::string* Secured::http_address_ = nullptr;

TEST_F(Secured, OwnerRunsAStudyOverTlsThroughMutuallyAuthenticatedWorkers) {
  const std::string id = AliceStudy();
  ASSERT_FALSE(id.empty());
  ClientEnvironment env(pki_->ca_cert, kAliceToken);
  cli::StudiesClient client(address());
  auto study = client.Get(id);
  ASSERT_TRUE(study.ok()) << study.status();
  EXPECT_EQ(study->owner(), "alice");
  EXPECT_EQ(study->evaluations_done(), 24);
  auto evaluations = client.Evaluations(id);
  ASSERT_TRUE(evaluations.ok()) << evaluations.status();
  EXPECT_EQ(evaluations->size(), 24u);
}

TEST_F(Secured, CallsWithoutValidCredentialsAreRefused) {
  {
    ClientEnvironment env(pki_->ca_cert, "");
    auto listed = cli::StudiesClient(address()).List();
    EXPECT_EQ(listed.status().code(), absl::StatusCode::kUnauthenticated) << listed.status();
    auto created = cli::StudiesClient(address()).Create(SmallStudy("anonymous"));
    EXPECT_EQ(created.status().code(), absl::StatusCode::kUnauthenticated);
  }
  {
    ClientEnvironment env(pki_->ca_cert, "alice-3f9c2a7d81b64e05a9d2");  // one digit off
    auto got = cli::StudiesClient(address()).Get(AliceStudy());
    EXPECT_EQ(got.status().code(), absl::StatusCode::kUnauthenticated);
    EXPECT_THAT(std::string(got.status().message()), Not(HasSubstr("a9d2")));
  }
  {
    ClientEnvironment env("", "");  // plaintext to a TLS port
    auto listed = cli::StudiesClient(address()).List();
    EXPECT_EQ(listed.status().code(), absl::StatusCode::kUnavailable) << listed.status();
  }
  {
    ClientEnvironment env("", kAliceToken);  // the client itself will not send a token in clear
    auto listed = cli::StudiesClient(address()).List();
    EXPECT_EQ(listed.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(std::string(listed.status().message()), HasSubstr("SPRUNG_TOKEN"));
  }
}

TEST_F(Secured, AnotherClientCannotSeeWatchCancelOrListTheStudy) {
  const std::string id = AliceStudy();
  ASSERT_FALSE(id.empty());
  ClientEnvironment env(pki_->ca_cert, kBobToken);
  cli::StudiesClient bob(address());
  EXPECT_EQ(bob.Get(id).status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(bob.Cancel(id).status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(bob.Front(id).status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(bob.Evaluations(id).status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(bob.Watch(id, absl::Seconds(20)).status().code(), absl::StatusCode::kNotFound);
  // The refusal reads exactly like an unknown id: it does not confirm that the study exists.
  EXPECT_EQ(std::string(bob.Get(id).status().message()),
            absl::StrReplaceAll(std::string(bob.Get("no-such-study").status().message()),
                                {{"no-such-study", id}}));
  auto listed = bob.List();
  ASSERT_TRUE(listed.ok()) << listed.status();
  for (const v1::Study& s : *listed) EXPECT_NE(s.id(), id);
  // Alice still sees it, and the CLI with Alice's token file shows it too.
  const std::string token_file = pki_->dir + "/alice.token";
  WriteFile(token_file, std::string(kAliceToken) + "\n");
  unsetenv("SPRUNG_TOKEN");
  setenv("SPRUNG_TOKEN_FILE", token_file.c_str(), 1);
  auto shown = testing::RunSprung({"show", id, "--json", "--coordinator", address()});
  unsetenv("SPRUNG_TOKEN_FILE");
  ASSERT_TRUE(shown.ok()) << shown.status();
  EXPECT_TRUE(shown->exit.success()) << shown->stderr_text;
  EXPECT_THAT(shown->stdout_text, HasSubstr(id));
}

TEST_F(Secured, NamesWithSqlAndShellMetacharactersAreStoredVerbatim) {
  const std::string name = "x'); DROP TABLE studies; -- $(rm -rf /) `id` \"q\" \\ ;|&";
  ClientEnvironment env(pki_->ca_cert, kBobToken);
  cli::StudiesClient bob(address());
  auto study = bob.Create(SmallStudy(name));
  ASSERT_TRUE(study.ok()) << study.status();
  auto got = bob.Get(study->id());
  ASSERT_TRUE(got.ok()) << got.status();
  EXPECT_EQ(got->name(), name);
  EXPECT_EQ(got->spec().name(), name);
}

TEST_F(Secured, WorkersAcceptOnlyTheCoordinatorsCertificateAndToken) {
  const std::string worker = (*workers_)[0]->address();
  {
    ClientEnvironment env(pki_->ca_cert, kWorkerToken);  // no client certificate
    auto models = cli::WorkerClient(worker).ListModels(absl::Seconds(10));
    EXPECT_EQ(models.status().code(), absl::StatusCode::kUnavailable) << models.status();
  }
  {
    ClientEnvironment env(pki_->ca_cert, kWorkerToken, pki_->stranger_cert, pki_->stranger_key);
    auto models = cli::WorkerClient(worker).ListModels(absl::Seconds(10));
    EXPECT_EQ(models.status().code(), absl::StatusCode::kUnavailable) << models.status();
  }
  {
    ClientEnvironment env(pki_->ca_cert, "", pki_->client_cert, pki_->client_key);  // no token
    auto models = cli::WorkerClient(worker).ListModels(absl::Seconds(10));
    EXPECT_EQ(models.status().code(), absl::StatusCode::kUnauthenticated) << models.status();
  }
  {
    ClientEnvironment env(pki_->ca_cert, kWorkerToken, pki_->client_cert, pki_->client_key);
    auto models = cli::WorkerClient(worker).ListModels(absl::Seconds(10));
    EXPECT_TRUE(models.ok()) << models.status();
  }
}

TEST_F(Secured, SecretsNeverReachTheLogs) {
  ASSERT_FALSE(AliceStudy().empty());
  std::vector<std::string> logs = {coordinator_->process().ReadStdout(),
                                   coordinator_->process().ReadStderr()};
  for (const auto& w : *workers_) {
    logs.push_back(w->process().ReadStdout());
    logs.push_back(w->process().ReadStderr());
  }
  std::ifstream key(pki_->server_key);
  std::string key_text((std::istreambuf_iterator<char>(key)), std::istreambuf_iterator<char>());
  const std::string key_body = key_text.substr(key_text.find('\n') + 1, 40);
  for (const std::string& log : logs) {
    EXPECT_THAT(log, Not(HasSubstr(kAliceToken)));
    EXPECT_THAT(log, Not(HasSubstr(kBobToken)));
    EXPECT_THAT(log, Not(HasSubstr(kWorkerToken)));
    EXPECT_THAT(log, Not(HasSubstr(key_body)));
  }
}

TEST_F(Secured, HttpApiNeedsATokenAndShowsOnlyTheOwnersStudies) {
  const std::string id = AliceStudy();
  ASSERT_FALSE(id.empty());
  const std::string& http = *http_address_;
  auto anonymous = view::HttpGet(http, "/api/studies");
  ASSERT_TRUE(anonymous.ok()) << anonymous.status();
  EXPECT_EQ(anonymous->status, 401);
  EXPECT_EQ(anonymous->headers["www-authenticate"], "Bearer");
  EXPECT_EQ(view::HttpGet(http, "/api/studies", absl::Seconds(10), "not-a-valid-token-at-all")
                ->status,
            401);
  auto bob_list = view::HttpGet(http, "/api/studies", absl::Seconds(10), kBobToken);
  ASSERT_TRUE(bob_list.ok());
  EXPECT_EQ(bob_list->status, 200);
  EXPECT_THAT(bob_list->body, Not(HasSubstr(id)));
  EXPECT_EQ(view::HttpGet(http, "/api/studies/" + id + "/bundle", absl::Seconds(10), kBobToken)
                ->status,
            404);
  auto alice = view::HttpGet(http, "/api/studies/" + id, absl::Seconds(10), kAliceToken);
  ASSERT_TRUE(alice.ok());
  EXPECT_EQ(alice->status, 200);
  EXPECT_THAT(alice->body, HasSubstr(id));
  // Probes and metrics carry no study data and stay open.
  EXPECT_EQ(view::HttpGet(http, "/healthz")->status, 200);
  EXPECT_EQ(view::HttpGet(http, "/metrics")->status, 200);
}

TEST(SecuritySettings, BinariesRefuseIncompleteTlsSettingsNamingTheFlag) {
  auto worker_binary = testing::WorkerBinary();
  ASSERT_TRUE(worker_binary.ok()) << worker_binary.status();
  testing::ChildProcessOptions worker_options;
  worker_options.binary = *worker_binary;
  worker_options.args = {"--listen", "127.0.0.1:0", "--tls-cert", "/nonexistent/server.pem"};
  auto worker = testing::RunCommand(worker_options, absl::Seconds(30));
  ASSERT_TRUE(worker.ok()) << worker.status();
  EXPECT_EQ(worker->exit.code, 2);
  EXPECT_THAT(worker->stderr_text, HasSubstr("--tls-key"));
  auto coordinator_binary = testing::BuiltBinary("coordinator/sprung-coordinator");
  ASSERT_TRUE(coordinator_binary.ok()) << coordinator_binary.status();
  testing::ChildProcessOptions coordinator_options;
  coordinator_options.binary = *coordinator_binary;
  coordinator_options.args = {"--listen",  "127.0.0.1:0",  "--db",         "postgresql:///unused",
                              "--workers", "127.0.0.1:1", "--token-file", "/nonexistent/tokens"};
  auto coordinator = testing::RunCommand(coordinator_options, absl::Seconds(30));
  ASSERT_TRUE(coordinator.ok()) << coordinator.status();
  EXPECT_EQ(coordinator->exit.code, 2);
  EXPECT_THAT(coordinator->stderr_text, HasSubstr("--token-file: cannot read"));
}

}  // namespace
}  // namespace sprung
