// LocalPostgres: a real, throw-away PostgreSQL server for tests.
//
// Start() runs initdb in a fresh directory under /tmp, picks a free loopback port, starts
// `postgres` listening on 127.0.0.1 only (its Unix socket in that directory; fsync off, since
// the data is disposable, but commits synchronous, so whatever was committed survives Kill()),
// waits until it accepts connections and creates a database. The
// destructor stops the server and deletes the directory. When the process runs as root the
// server runs as the `postgres` system user, because PostgreSQL refuses to run as root.
//
// Tests must not skip when the server cannot start: assert on the returned status so that
// the reason (missing binaries, initdb's log, ...) is the failure message.
//
//   absl::StatusOr<std::unique_ptr<LocalPostgres>> pg = LocalPostgres::Start();
//   ASSERT_TRUE(pg.ok()) << pg.status();
//   auto store = PostgresStudyStore::Connect((*pg)->ConnectionString(), {});
//
// Thread safety: not thread-safe; drive one instance from one thread. The server is tied to
// the thread that (re)started it: if that thread exits, the server gets SIGKILL, so a crashed
// test leaves nothing behind. Start, Restart and Shared from a long-lived thread (the main one).
#ifndef SPRUNG_STORAGE_POSTGRES_TESTING_LOCAL_POSTGRES_H_
#define SPRUNG_STORAGE_POSTGRES_TESTING_LOCAL_POSTGRES_H_

#include <sys/types.h>

#include <chrono>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "storage/postgres/testing/subprocess.h"

namespace sprung::pgtest {

class LocalPostgres {
 public:
  struct Options {
    // Directory holding initdb, postgres and pg_ctl. Empty: $SPRUNG_PG_BINDIR when set, else
    // the newest /usr/lib/postgresql/*/bin, else `pg_config --bindir`.
    std::string bin_dir;
    // The database created at start, which ConnectionString() and Url() name.
    std::string database = "sprung";
    // How long initdb and each server start may take before Start/Restart give up.
    std::chrono::seconds start_timeout{60};

    // INVALID_ARGUMENT naming the field.
    absl::Status Validate() const;
  };

  static absl::StatusOr<std::unique_ptr<LocalPostgres>> Start();
  static absl::StatusOr<std::unique_ptr<LocalPostgres>> Start(const Options& options);

  // One server shared by every test of the process, started on the first call and stopped at
  // exit. Pair it with CreateUniqueDatabase() to give each test a fresh database.
  // Returns the same error on every call when the first start failed.
  static absl::StatusOr<LocalPostgres*> Shared();

  LocalPostgres(const LocalPostgres&) = delete;
  LocalPostgres& operator=(const LocalPostgres&) = delete;
  // Stops the server (fast shutdown, SIGKILL if it hangs) and removes its directory.
  ~LocalPostgres();

  // libpq key/value connection string: "host=127.0.0.1 port=N dbname=D user=postgres ...".
  std::string ConnectionString() const { return ConnectionString(options_.database); }
  std::string ConnectionString(const std::string& database) const;
  // The same as a URL: "postgresql://postgres@127.0.0.1:N/D".
  std::string Url() const { return Url(options_.database); }
  std::string Url(const std::string& database) const;
  int port() const { return port_; }
  const std::string& directory() const { return dir_; }
  bool running() const { return pid_ > 0; }

  // Creates database `name` (lower-case letters, digits and '_', at most 63, starting with a
  // letter) and returns its connection string.
  absl::StatusOr<std::string> CreateDatabase(const std::string& name);
  // Creates "<prefix>_<n>" with a process-wide counter n; returns its connection string.
  absl::StatusOr<std::string> CreateUniqueDatabase(const std::string& prefix = "test");

  // Fast shutdown (SIGINT: running transactions are rolled back, clients disconnected); waits
  // for the server to exit. No-op when not running.
  absl::Status Stop();
  // Stop() if running, then start again on the same port and data directory.
  absl::Status Restart();
  // SIGKILL to the server and all its backends at once, like a machine losing power. Restart()
  // starts it again (PostgreSQL then runs crash recovery).
  void Kill();

  // The end of the server's log, for failure messages.
  std::string LogTail() const;

 private:
  LocalPostgres(Options options, RunAs who, std::string bin_dir, std::string dir);
  absl::Status InitDb();
  // Starts postgres on port_ and waits until it answers. When `may_change_port`, a port taken
  // in the meantime by someone else is replaced by another free one.
  absl::Status StartServer(bool may_change_port);

  Options options_;
  RunAs who_;
  std::string bin_dir_;
  std::string dir_;  // owned by `who_`; holds data/, the socket and postgres.log
  int port_ = 0;
  pid_t pid_ = -1;  // the postmaster, leader of its own process group; -1 when stopped
};

}  // namespace sprung::pgtest

#endif  // SPRUNG_STORAGE_POSTGRES_TESTING_LOCAL_POSTGRES_H_
