// sprung-worker: serves sprung.v1.Simulator (plus grpc.health.v1 and server reflection).
//
//   sprung-worker --listen HOST:PORT [--threads N] [--max-message-mb M] [--name NAME]
//                 [--tls-cert F --tls-key F [--tls-client-ca F]] [--token-file F]
//
// With --tls-client-ca only callers holding a certificate that CA signed get through (the
// coordinator's); with --token-file only callers sending one of its bearer tokens.
//
// Prints "sprung-worker listening on HOST:PORT" once it accepts calls (with the bound port
// when PORT is 0), and exits 0 after a clean shutdown on SIGTERM or SIGINT.
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "CLI/CLI.hpp"
#include "common/security/security_flags.h"
#include "common/version/version.h"
#include "grpcpp/ext/proto_server_reflection_plugin.h"
#include "grpcpp/grpcpp.h"
#include "grpcpp/health_check_service_interface.h"
#include "worker/service/simulator_service.h"

namespace {

struct Flags {
  std::string listen;
  int threads = 0;
  // A batch of 64 candidates with a few recorded series is a few MiB; 64 MiB leaves room for
  // measured input series without letting one call exhaust memory.
  int max_message_mb = 64;
  std::string name;
  double shutdown_grace_s = 10.0;
  sprung::security::ServerSecurityFlags security;
  int prepared_cache_entries = 16;
};

// "host:port" -> {host, port}; the port is whatever follows the last ':' so "[::1]:0" works.
bool SplitHostPort(const std::string& address, std::string* host, std::string* port) {
  const std::size_t colon = address.rfind(':');
  if (colon == std::string::npos || colon + 1 == address.size()) return false;
  *host = address.substr(0, colon);
  *port = address.substr(colon + 1);
  return port->find_first_not_of("0123456789") == std::string::npos;
}

// A wildcard address is no use to a reader of EvaluateResponse.worker; name the machine.
std::string WorkerName(const std::string& host, int port) {
  std::string shown = host;
  if (host.empty() || host == "0.0.0.0" || host == "[::]" || host == "::") {
    char buffer[256] = {};
    if (gethostname(buffer, sizeof(buffer) - 1) == 0) shown = buffer;
  }
  return shown + ":" + std::to_string(port);
}

}  // namespace

int main(int argc, char** argv) {
  Flags flags;
  CLI::App app{"sprung-worker: stateless Sprung simulation worker (gRPC sprung.v1.Simulator)"};
  app.set_version_flag("--version", sprung::VersionLine("sprung-worker"),
                       "print the version and exit");
  app.add_option("--listen", flags.listen, "HOST:PORT to listen on; port 0 picks a free port")
      ->required();
  app.add_option("--threads", flags.threads, "simulation threads (default: hardware concurrency)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-message-mb", flags.max_message_mb,
                 "largest request or response in MiB (default 64)")
      ->check(CLI::Range(1, 2047));
  app.add_option("--name", flags.name, "name reported in responses (default HOST:PORT)");
  app.add_option("--shutdown-grace", flags.shutdown_grace_s,
                 "seconds in-flight calls get to finish on SIGTERM (default 10)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--prepared-cache-entries", flags.prepared_cache_entries,
                 "prepared requests kept by content; 0 prepares every batch afresh (default 16)")
      ->check(CLI::NonNegativeNumber);
  flags.security.Register(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  std::string host, port_text;
  if (!SplitHostPort(flags.listen, &host, &port_text)) {
    std::cerr << "sprung-worker: --listen: expected HOST:PORT, got '" << flags.listen << "'\n";
    return 2;
  }

  // Block the shutdown signals before any thread exists so every thread inherits the mask
  // and only the sigwait thread below ever receives them.
  sigset_t shutdown_signals;
  sigemptyset(&shutdown_signals);
  sigaddset(&shutdown_signals, SIGTERM);
  sigaddset(&shutdown_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &shutdown_signals, nullptr);

  sprung::worker::SimulatorServiceOptions options;
  options.threads = flags.threads;
  options.prepared_cache.max_entries = static_cast<std::size_t>(flags.prepared_cache_entries);
  auto service = sprung::worker::SimulatorService::Create(options);
  if (!service.ok()) {
    std::cerr << "sprung-worker: " << service.status().message() << "\n";
    return 2;
  }

  auto credentials = flags.security.Credentials();
  if (!credentials.ok()) {
    std::cerr << "sprung-worker: " << credentials.status().message() << "\n";
    return 2;
  }

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int selected_port = 0;
  builder.AddListeningPort(flags.listen, *credentials, &selected_port);
  builder.RegisterService(service->get());
  const int max_bytes = flags.max_message_mb * 1024 * 1024;
  builder.SetMaxReceiveMessageSize(max_bytes);
  builder.SetMaxSendMessageSize(max_bytes);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (server == nullptr || selected_port == 0) {
    std::cerr << "sprung-worker: cannot listen on " << flags.listen << "\n";
    return 1;
  }
  // The name is only known now (port 0); the service reads it per response, so set it before
  // announcing readiness. Responses before this line cannot happen: nobody knows the port.
  (*service)->set_worker_name(flags.name.empty() ? WorkerName(host, selected_port) : flags.name);
  server->GetHealthCheckService()->SetServingStatus(true);

  std::thread signal_thread([&] {
    int signal_number = 0;
    sigwait(&shutdown_signals, &signal_number);
    std::cerr << "sprung-worker: " << (signal_number == SIGTERM ? "SIGTERM" : "SIGINT")
              << ", shutting down\n";
    // Health first, so a load balancer stops sending work while in-flight calls finish.
    server->GetHealthCheckService()->SetServingStatus(false);
    const auto grace = std::chrono::milliseconds(static_cast<long>(flags.shutdown_grace_s * 1e3));
    server->Shutdown(std::chrono::system_clock::now() + grace);
  });

  std::cout << "sprung-worker listening on " << host << ":" << selected_port << std::endl;
  server->Wait();
  signal_thread.join();
  // Pool tasks may still hold calls that Shutdown cancelled; let them finish before the
  // server (and the calls it owns) goes away.
  (*service)->Drain();
  server.reset();
  std::cerr << "sprung-worker: stopped\n";
  return 0;
}
