#include "storage/postgres/testing/local_postgres.h"

#include <arpa/inet.h>
#include <libpq-fe.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"
#include "common/status_macros.h"

namespace sprung::pgtest {
namespace fs = std::filesystem;
namespace {

bool IsExecutable(const fs::path& path) { return access(path.c_str(), X_OK) == 0; }

absl::StatusOr<std::string> FindBinDir(const std::string& configured) {
  std::vector<std::string> candidates;
  if (!configured.empty()) candidates.push_back(configured);
  if (const char* env = std::getenv("SPRUNG_PG_BINDIR"); env != nullptr && *env != '\0') {
    candidates.push_back(env);
  }
  // Debian installs each major version side by side; prefer the newest.
  std::vector<std::string> versions;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/usr/lib/postgresql", ec)) {
    versions.push_back((entry.path() / "bin").string());
  }
  std::sort(versions.begin(), versions.end(), [](const std::string& a, const std::string& b) {
    return std::atoi(fs::path(a).parent_path().filename().c_str()) >
           std::atoi(fs::path(b).parent_path().filename().c_str());
  });
  candidates.insert(candidates.end(), versions.begin(), versions.end());
  if (FILE* pipe = popen("pg_config --bindir 2>/dev/null", "r"); pipe != nullptr) {
    char line[4096] = {0};
    if (std::fgets(line, sizeof(line), pipe) != nullptr) {
      candidates.emplace_back(absl::StripAsciiWhitespace(line));
    }
    pclose(pipe);
  }
  for (const std::string& dir : candidates) {
    if (IsExecutable(fs::path(dir) / "initdb") && IsExecutable(fs::path(dir) / "postgres")) {
      return dir;
    }
  }
  return absl::FailedPreconditionError(
      "no PostgreSQL server binaries (initdb, postgres) found in $SPRUNG_PG_BINDIR, "
      "/usr/lib/postgresql/*/bin or `pg_config --bindir`; install Debian's postgresql package");
}

absl::StatusOr<int> FreeLoopbackPort() {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return absl::InternalError(absl::StrCat("socket: ", strerror(errno)));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof(addr);
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    int err = errno;
    close(fd);
    return absl::InternalError(absl::StrCat("bind 127.0.0.1:0: ", strerror(err)));
  }
  close(fd);
  return ntohs(addr.sin_port);
}

bool ValidDatabaseName(const std::string& name) {
  if (name.empty() || name.size() > 63 || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

}  // namespace

absl::Status LocalPostgres::Options::Validate() const {
  if (!ValidDatabaseName(database)) {
    return absl::InvalidArgumentError("LocalPostgres::Options::database must be [a-z][a-z0-9_]*");
  }
  if (start_timeout.count() <= 0) {
    return absl::InvalidArgumentError("LocalPostgres::Options::start_timeout must be positive");
  }
  return absl::OkStatus();
}

LocalPostgres::LocalPostgres(Options options, RunAs who, std::string bin_dir, std::string dir)
    : options_(std::move(options)), who_(who), bin_dir_(std::move(bin_dir)), dir_(std::move(dir)) {}

absl::StatusOr<std::unique_ptr<LocalPostgres>> LocalPostgres::Start() { return Start(Options()); }

absl::StatusOr<std::unique_ptr<LocalPostgres>> LocalPostgres::Start(const Options& options) {
  if (absl::Status valid = options.Validate(); !valid.ok()) return valid;
  SPRUNG_ASSIGN_OR_RETURN(std::string bin_dir, FindBinDir(options.bin_dir));
  SPRUNG_ASSIGN_OR_RETURN(RunAs who, PostgresIdentity());

  // /tmp rather than the build tree: the postgres user must be able to reach every parent.
  std::string dir_template = (fs::temp_directory_path() / "sprung-pg-XXXXXX").string();
  if (mkdtemp(dir_template.data()) == nullptr) {
    return absl::InternalError(absl::StrCat("mkdtemp ", dir_template, ": ", strerror(errno)));
  }
  if (who.uid.has_value() && chown(dir_template.c_str(), *who.uid, *who.gid) != 0) {
    int err = errno;
    fs::remove_all(dir_template);
    return absl::InternalError(absl::StrCat("chown ", dir_template, ": ", strerror(err)));
  }
  // From here on the destructor removes the directory, whatever fails.
  std::unique_ptr<LocalPostgres> pg(new LocalPostgres(options, who, bin_dir, dir_template));
  if (absl::Status s = pg->InitDb(); !s.ok()) return s;
  if (absl::Status s = pg->StartServer(/*may_change_port=*/true); !s.ok()) return s;
  if (absl::StatusOr<std::string> db = pg->CreateDatabase(options.database); !db.ok()) {
    return db.status();
  }
  return pg;
}

absl::StatusOr<LocalPostgres*> LocalPostgres::Shared() {
  // Started once (static initialisation is thread-safe) and destroyed at exit, which stops the
  // server and removes its directory.
  static absl::StatusOr<std::unique_ptr<LocalPostgres>> shared = Start();
  if (!shared.ok()) return shared.status();
  return shared->get();
}

LocalPostgres::~LocalPostgres() {
  if (!Stop().ok()) Kill();
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

std::string LocalPostgres::ConnectionString(const std::string& database) const {
  return absl::StrCat("host=127.0.0.1 port=", port_, " dbname=", database,
                      " user=postgres connect_timeout=5");
}

std::string LocalPostgres::Url(const std::string& database) const {
  return absl::StrCat("postgresql://postgres@127.0.0.1:", port_, "/", database);
}

std::string LocalPostgres::LogTail() const { return FileTail(dir_ + "/postgres.log"); }

absl::Status LocalPostgres::InitDb() {
  // --no-sync and the C locale: fast, and independent of the locales the machine has.
  return RunToCompletion({bin_dir_ + "/initdb", "-D", dir_ + "/data", "-U", "postgres",
                          "--auth=trust", "--encoding=UTF8", "--locale=C", "--no-sync"},
                         dir_ + "/initdb.log", dir_, who_, options_.start_timeout);
}

absl::Status LocalPostgres::StartServer(bool may_change_port) {
  // Retried until start_timeout: on a loaded machine the backends of a killed server can hold
  // its shared memory for seconds, longer than a fixed handful of short retries.
  const auto give_up = std::chrono::steady_clock::now() + options_.start_timeout;
  int attempts = 0;
  for (int attempt = 0; attempt == 0 || std::chrono::steady_clock::now() < give_up; ++attempt) {
    attempts = attempt + 1;
    if (port_ == 0 || (attempt > 0 && may_change_port)) {
      SPRUNG_ASSIGN_OR_RETURN(int port, FreeLoopbackPort());
      port_ = port;
    }
    // fsync=off and full_page_writes=off only matter if the machine itself crashes. Commits
    // stay synchronous: a committed transaction is in the kernel's page cache and survives
    // Kill(), which the fault tests rely on.
    SPRUNG_ASSIGN_OR_RETURN(
        pid_t pid,
        (Spawn({bin_dir_ + "/postgres", "-D", dir_ + "/data", "-p", std::to_string(port_), "-k",
                dir_, "-c", "listen_addresses=127.0.0.1", "-c", "fsync=off", "-c",
                "full_page_writes=off", "-c", "max_connections=200"},
               dir_ + "/postgres.log", dir_, who_)));
    pid_ = pid;
    const std::string conninfo = ConnectionString("postgres");
    const auto deadline = std::chrono::steady_clock::now() + options_.start_timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (PQping(conninfo.c_str()) == PQPING_OK) return absl::OkStatus();
      if (WaitFor(pid_, std::chrono::milliseconds(50)).has_value()) {
        pid_ = -1;
        break;  // it exited; find out why below
      }
    }
    if (pid_ > 0) {  // still not answering: give up on this server
      Kill();
      return absl::DeadlineExceededError(
          absl::StrCat("postgres did not accept connections on port ", port_, " within ",
                       options_.start_timeout.count(), " s; log:\n", LogTail()));
    }
    const std::string log = LogTail();
    // A port that was free when picked can be taken before postgres binds it; after a Kill()
    // the old backends may hold the shared memory for a moment. Both pass: try again.
    const bool port_taken = absl::StrContains(log, "could not bind") ||
                            absl::StrContains(log, "Address already in use");
    const bool old_server_lingers = absl::StrContains(log, "shared memory block is still in use");
    if (!(port_taken || old_server_lingers)) {
      return absl::InternalError(absl::StrCat("postgres exited at start; log:\n", log));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return absl::UnavailableError(absl::StrCat("postgres could not start after ", attempts,
                                             " attempts in ", options_.start_timeout.count(),
                                             " s; log:\n", LogTail()));
}

absl::StatusOr<std::string> LocalPostgres::CreateDatabase(const std::string& name) {
  if (!ValidDatabaseName(name)) {
    return absl::InvalidArgumentError(absl::StrCat("invalid database name \"", name, "\""));
  }
  PGconn* conn = PQconnectdb(ConnectionString("postgres").c_str());
  if (PQstatus(conn) != CONNECTION_OK) {
    std::string error = PQerrorMessage(conn);
    PQfinish(conn);
    return absl::UnavailableError(absl::StrCat("connect to the test server: ", error));
  }
  // CREATE DATABASE takes an identifier, which no query parameter can carry; the name was
  // checked against [a-z][a-z0-9_]* above and is quoted as well.
  char* quoted = PQescapeIdentifier(conn, name.c_str(), name.size());
  std::string sql = absl::StrCat("CREATE DATABASE ", quoted);
  PQfreemem(quoted);
  PGresult* result = PQexec(conn, sql.c_str());
  absl::Status status = absl::OkStatus();
  if (PQresultStatus(result) != PGRES_COMMAND_OK) {
    status = absl::InternalError(absl::StrCat(sql, ": ", PQresultErrorMessage(result)));
  }
  PQclear(result);
  PQfinish(conn);
  if (!status.ok()) return status;
  return ConnectionString(name);
}

absl::StatusOr<std::string> LocalPostgres::CreateUniqueDatabase(const std::string& prefix) {
  static std::atomic<int> counter{0};
  return CreateDatabase(absl::StrCat(prefix, "_", counter.fetch_add(1)));
}

absl::Status LocalPostgres::Stop() {
  if (pid_ <= 0) return absl::OkStatus();
  kill(pid_, SIGINT);  // fast shutdown
  if (!WaitFor(pid_, std::chrono::seconds(30)).has_value()) {
    Kill();
    return absl::DeadlineExceededError("postgres did not stop within 30 s; killed it");
  }
  pid_ = -1;
  return absl::OkStatus();
}

absl::Status LocalPostgres::Restart() {
  if (absl::Status s = Stop(); !s.ok()) return s;
  return StartServer(/*may_change_port=*/false);
}

void LocalPostgres::Kill() {
  if (pid_ <= 0) return;
  kill(-pid_, SIGKILL);  // the whole process group: postmaster and backends
  WaitFor(pid_, std::chrono::seconds(10));
  pid_ = -1;
}

}  // namespace sprung::pgtest
