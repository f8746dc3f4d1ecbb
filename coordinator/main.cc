// sprung-coordinator: serves sprung.v1.Studies (plus grpc.health.v1 and server reflection),
// runs studies on a pool of sprung-worker processes and keeps everything in PostgreSQL.
//
//   sprung-coordinator --listen HOST:PORT --db POSTGRES_URL --workers LIST_OR_DNS
//                      [--http-listen HOST:PORT] [--web-root DIR]
//                      [--tls-cert F --tls-key F [--tls-client-ca F]] [--token-file F]
//                      [--worker-tls-ca F [--worker-tls-cert F --worker-tls-key F]]
//                      [--worker-token-file F]          (docs/security.md)
//
// With --http-listen it also serves /healthz, /readyz, Prometheus /metrics, the JSON API and
// the dashboard (docs/dashboard.md) and prints "sprung-coordinator http on HOST:PORT".
//
// Prints "sprung-coordinator listening on HOST:PORT" once it accepts calls (the bound port
// when PORT is 0), resumes unfinished studies from their checkpoints, and on SIGTERM or SIGINT
// stops without changing their stored state, so the next start resumes them again.
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "CLI/CLI.hpp"
#include "absl/strings/str_cat.h"
#include "common/security/security_flags.h"
#include "common/version/version.h"
#include "coordinator/dispatch/grpc/grpc_evaluator.h"
#include "coordinator/http/coordinator_metrics.h"
#include "coordinator/http/dashboard_routes.h"
#include "coordinator/http/http_server.h"
#include "coordinator/metered_store/metered_study_store.h"
#include "coordinator/http/readiness.h"
#include "coordinator/http/view/web_assets.h"
#include "coordinator/metrics/registry.h"
#include "coordinator/service/studies_service.h"
#include "coordinator/study/study_manager.h"
#include "grpcpp/ext/proto_server_reflection_plugin.h"
#include "grpcpp/grpcpp.h"
#include "grpcpp/health_check_service_interface.h"
#include "spdlog/sinks/stdout_sinks.h"
#include "spdlog/spdlog.h"
#include "storage/postgres/postgres_study_store.h"

namespace {

std::string Env(const char* name) {
  const char* v = std::getenv(name);
  return v == nullptr ? "" : v;
}

// The database password from a file (a Docker or Kubernetes secret), handed to libpq through
// PGPASSWORD so it never appears in the URL, the process list or a log. False when unreadable.
bool LoadPasswordFile(const std::string& path) {
  std::ifstream in(path);
  std::string password;
  if (!in || !std::getline(in, password)) return false;
  while (!password.empty() && (password.back() == '\r' || password.back() == ' ')) {
    password.pop_back();
  }
  return setenv("PGPASSWORD", password.c_str(), 1) == 0;
}

// The default replica id: the host name (in Kubernetes the pod's, in compose the
// container's) and the process id, so that two processes never share one, even on one host
// or with host networking. A stable --replica-id lets a restarted replica take its studies
// back at once instead of after their leases expire.
std::string DefaultReplicaId() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0 || name[0] == '\0') {
    std::snprintf(name, sizeof(name), "coordinator");
  }
  return absl::StrCat(name, ":", getpid());
}

}  // namespace

int main(int argc, char** argv) {
  std::string listen = "127.0.0.1:7070";
  std::string db = Env("SPRUNG_DB");
  std::string workers = Env("SPRUNG_WORKERS");
  int batch_in_flight = 2;
  int parallel_evaluations = 0;  // 0: one per listed worker target
  double call_timeout_s = 60.0;
  // Defaults are GrpcEvaluatorOptions' and RunnerOptions'; the flags exist so fault tests
  // (tests/reliability_*_test.cc) and impatient operators can shorten them.
  double worker_backoff_max_s = 5.0;
  double waiting_after_s = 2.0;
  double store_retry_max_s = 5.0;
  std::string replica_id = Env("SPRUNG_REPLICA_ID");
  double lease_ttl_s = 15.0;
  std::string http_listen = Env("SPRUNG_HTTP_LISTEN");
  std::string web_root;
  CLI::App app{"sprung-coordinator: runs Sprung studies on sprung-worker processes"};
  app.set_version_flag("--version", sprung::VersionLine("sprung-coordinator"),
                       "print the version and exit");
  app.add_option("--listen", listen, "HOST:PORT to listen on; port 0 picks a free port");
  app.add_option("--db", db, "PostgreSQL URL or conninfo (env SPRUNG_DB)");
  app.add_option("--workers", workers,
                 "worker targets: host:port[,host:port...] or dns:///host:port (env SPRUNG_WORKERS)");
  app.add_option("--in-flight", batch_in_flight, "batches in flight per worker (default 2)")
      ->check(CLI::Range(1, 1024));
  app.add_option("--parallel-evaluations", parallel_evaluations,
                 "points a Bayesian study proposes at once when its spec sets no batch_size "
                 "(default: the number of listed worker targets)")
      ->check(CLI::Range(1, 4096));
  app.add_option("--call-timeout", call_timeout_s,
                 "deadline of one worker call in seconds (default 60)")
      ->check(CLI::PositiveNumber);
  app.add_option("--worker-backoff-max", worker_backoff_max_s,
                 "longest pause, in seconds, before a failing worker is tried again (default 5)")
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--waiting-after", waiting_after_s,
                 "seconds without a reachable worker before a study shows WAITING (default 2)")
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--store-retry-max", store_retry_max_s,
                 "longest pause, in seconds, between commits while PostgreSQL is away "
                 "(default 5)")
      ->check(CLI::Range(0.2, 3600.0));
  app.add_option("--replica-id", replica_id,
                 "this coordinator's name among replicas sharing the database; each study runs on "
                 "the replica holding its lease (default: HOST:PID; env SPRUNG_REPLICA_ID)");
  app.add_option("--lease-ttl", lease_ttl_s,
                 "seconds a study's lease lasts unrenewed: how long a dead replica's studies wait "
                 "before another resumes them (default 15)")
      ->check(CLI::Range(1.0, 3600.0));
  app.add_option("--http-listen", http_listen,
                 "HOST:PORT for /healthz, /readyz, /metrics and the dashboard; port 0 picks a "
                 "free port; empty: no HTTP (env SPRUNG_HTTP_LISTEN)");
  app.add_option("--web-root", web_root,
                 "directory of the dashboard's built files (default: $SPRUNG_WEB_ROOT, else "
                 "<binary>/../share/sprung/web, else /usr/share/sprung/web)");
  // docs/security.md: TLS and client tokens on the Studies port, credentials for the workers.
  sprung::security::ServerSecurityFlags server_security;
  server_security.Register(app);
  sprung::security::WorkerClientFlags worker_security;
  worker_security.Register(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  auto server_credentials = server_security.Credentials();
  auto worker_credentials = worker_security.Credentials();
  for (const absl::Status& s : {server_credentials.status(), worker_credentials.status()}) {
    if (!s.ok()) {
      std::cerr << "sprung-coordinator: " << s.message() << "\n";
      return 2;
    }
  }
  if (db.empty()) {
    std::cerr << "sprung-coordinator: --db: a PostgreSQL URL is required (or SPRUNG_DB)\n";
    return 2;
  }
  if (workers.empty()) {
    std::cerr << "sprung-coordinator: --workers: at least one worker is required "
                 "(or SPRUNG_WORKERS)\n";
    return 2;
  }

  // Structured log lines on stderr: `ts=... level=info study=ID state=running ...`
  // ($SPRUNG_LOG_LEVEL: debug, info (default), warn, error, off).
  spdlog::set_default_logger(spdlog::stderr_logger_mt("sprung"));
  spdlog::set_pattern("ts=%Y-%m-%dT%H:%M:%S.%eZ level=%l %v", spdlog::pattern_time_type::utc);
  spdlog::set_level(spdlog::level::from_str(Env("SPRUNG_LOG_LEVEL").empty()
                                                ? "info"
                                                : Env("SPRUNG_LOG_LEVEL")));

  sigset_t shutdown_signals;
  sigemptyset(&shutdown_signals);
  sigaddset(&shutdown_signals, SIGTERM);
  sigaddset(&shutdown_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &shutdown_signals, nullptr);

  if (const std::string file = Env("SPRUNG_DB_PASSWORD_FILE"); !file.empty()) {
    if (!LoadPasswordFile(file)) {
      std::cerr << "sprung-coordinator: SPRUNG_DB_PASSWORD_FILE: cannot read " << file << "\n";
      return 2;
    }
  }
  std::shared_ptr<const sprung::security::TokenTable> http_tokens;
  if (!http_listen.empty()) {
    auto hp = sprung::http::SplitHostPort(http_listen, "--http-listen");
    if (!hp.ok()) {
      std::cerr << "sprung-coordinator: " << hp.status().message() << "\n";
      return 2;
    }
    if (server_security.authenticates()) {
      // The HTTP port has no TLS of its own: with tokens it serves loopback only, for a TLS
      // reverse proxy in front (docs/security.md), so no token ever crosses a network in clear.
      if (hp->first != "127.0.0.1" && hp->first != "localhost" && hp->first != "[::1]" &&
          hp->first != "::1") {
        std::cerr << "sprung-coordinator: --http-listen: with --token-file the HTTP port carries "
                     "bearer tokens and must listen on loopback (127.0.0.1) behind a TLS proxy, "
                     "not on '" << hp->first << "'\n";
        return 2;
      }
      auto table = sprung::security::TokenTable::Load(server_security.token_file, "--token-file");
      if (!table.ok()) {
        std::cerr << "sprung-coordinator: " << table.status().message() << "\n";
        return 2;
      }
      http_tokens = std::make_shared<const sprung::security::TokenTable>(std::move(*table));
    }
    if (web_root.empty()) web_root = sprung::view::DefaultWebRoot();
    if (absl::Status s = sprung::view::CheckWebRoot(web_root); !s.ok()) {
      // The API and metrics still work; only the page is missing.
      std::cerr << "sprung-coordinator: --web-root: " << s.message()
                << " (the dashboard page is not served)\n";
      web_root.clear();
    }
  }
  auto postgres = sprung::storage::PostgresStudyStore::Connect(db, {});
  if (!postgres.ok()) {
    std::cerr << "sprung-coordinator: --db: " << postgres.status().message() << "\n";
    return 1;
  }
  // Every database write is timed and every stored evaluation counted (sprung_db_*,
  // sprung_evaluations_total), whether or not the HTTP port is on.
  sprung::metrics::Registry registry;
  const sprung::BuildVersion& build = sprung::ThisBuild();
  registry
      .AddGauge("sprung_build_info", "the build that answers (always 1; its labels say which)",
                {{"version", build.version}, {"commit", build.commit},
                 {"build_type", build.build_type}})
      ->Set(1);
  sprung::coordinator::MeteredStudyStore metered_store(postgres->get(), &registry);
  sprung::storage::StudyStore* store = &metered_store;
  sprung::coordinator::GrpcEvaluatorOptions eval_options;
  eval_options.targets = sprung::coordinator::ParseTargets(workers);
  eval_options.max_in_flight_per_target = batch_in_flight;
  eval_options.call_deadline =
      std::chrono::milliseconds(static_cast<long>(call_timeout_s * 1000));
  eval_options.backoff_max =
      std::chrono::milliseconds(static_cast<long>(worker_backoff_max_s * 1000));
  eval_options.backoff_initial = std::min(eval_options.backoff_initial, eval_options.backoff_max);
  eval_options.waiting_after = std::chrono::milliseconds(static_cast<long>(waiting_after_s * 1000));
  eval_options.on_call_done = sprung::http::WorkerCallObserver(&registry);
  eval_options.credentials = *worker_credentials;
  auto evaluator = sprung::coordinator::GrpcEvaluator::Create(eval_options);
  if (!evaluator.ok()) {
    std::cerr << "sprung-coordinator: " << evaluator.status().message() << "\n";
    return 2;
  }
  sprung::coordinator::RunnerOptions runner_options;
  runner_options.store_retry_max =
      std::chrono::milliseconds(static_cast<long>(store_retry_max_s * 1000));
  runner_options.store_retry_initial =
      std::min(runner_options.store_retry_initial, runner_options.store_retry_max);
  sprung::coordinator::LeaseOptions lease_options;
  lease_options.holder = replica_id.empty() ? DefaultReplicaId() : replica_id;
  lease_options.ttl = std::chrono::milliseconds(static_cast<long>(lease_ttl_s * 1000));
  sprung::coordinator::StudyManager manager(store, evaluator->get(), runner_options,
                                            lease_options);
  sprung::coordinator::StudiesServiceOptions service_options;
  service_options.parallel_evaluations =
      parallel_evaluations > 0 ? parallel_evaluations
                               : static_cast<int>(eval_options.targets.size());
  sprung::coordinator::StudiesService service(store, &manager, service_options);
  sprung::http::RegisterDispatchMetrics(&registry, evaluator->get());
  sprung::http::RegisterStudyMetrics(&registry, store);

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int selected_port = 0;
  builder.AddListeningPort(listen, *server_credentials, &selected_port);
  builder.RegisterService(&service);
  builder.SetMaxReceiveMessageSize(64 << 20);
  builder.SetMaxSendMessageSize(64 << 20);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (server == nullptr || selected_port == 0) {
    std::cerr << "sprung-coordinator: cannot listen on " << listen << "\n";
    return 1;
  }
  manager.SetAdopter([&service] {
    auto adopted = service.ResumeUnfinished();
    if (!adopted.ok()) {
      spdlog::warn("event=adopt_failed reason=\"{}\"", std::string(adopted.status().message()));
    } else if (*adopted > 0) {
      spdlog::info("event=studies_adopted count={}", *adopted);
    }
  });
  auto resumed = service.ResumeUnfinished();
  if (!resumed.ok()) {
    std::cerr << "sprung-coordinator: resuming studies: " << resumed.status().message() << "\n";
  } else if (*resumed > 0) {
    std::cerr << "sprung-coordinator: resumed " << *resumed << " unfinished studies\n";
  }
  server->GetHealthCheckService()->SetServingStatus(true);

  std::unique_ptr<sprung::http::ReadinessProbe> readiness;
  std::unique_ptr<sprung::http::DashboardRoutes> routes;
  std::unique_ptr<sprung::http::HttpServer> http_server;
  if (!http_listen.empty()) {
    // The probe reaches the workers as the dispatcher does: with TLS to TLS workers.
    sprung::http::ReadinessOptions readiness_options;
    readiness_options.credentials = eval_options.credentials;
    readiness = std::make_unique<sprung::http::ReadinessProbe>(store, eval_options.targets,
                                                               readiness_options);
    routes = std::make_unique<sprung::http::DashboardRoutes>(&service, readiness.get(),
                                                             &registry, web_root);
    if (http_tokens != nullptr) routes->RequireTokens(http_tokens);
    sprung::http::HttpServerOptions http_options;
    http_options.listen = http_listen;
    auto started = sprung::http::HttpServer::Start(
        http_options, [r = routes.get()](const sprung::http::HttpRequest& q) { return r->Handle(q); });
    if (!started.ok()) {
      std::cerr << "sprung-coordinator: " << started.status().message() << "\n";
      server->Shutdown();
      service.Drain();
      manager.Shutdown();
      return 1;
    }
    http_server = *std::move(started);
    spdlog::info("event=http_listening address={}:{} web_root=\"{}\"", http_server->host(),
                 http_server->port(), web_root);
    std::cout << "sprung-coordinator http on " << http_server->host() << ":" << http_server->port()
              << std::endl;
  }

  std::thread signal_thread([&] {
    int signal_number = 0;
    sigwait(&shutdown_signals, &signal_number);
    std::cerr << "sprung-coordinator: shutting down\n";
    server->GetHealthCheckService()->SetServingStatus(false);
    server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(5));
  });
  const std::string host = listen.substr(0, listen.rfind(':'));
  std::cout << "sprung-coordinator listening on " << host << ":" << selected_port << std::endl;
  server->Wait();
  signal_thread.join();
  if (http_server != nullptr) http_server->Stop();
  service.Drain();
  manager.Shutdown();
  server.reset();
  std::cerr << "sprung-coordinator: stopped\n";
  return 0;
}
