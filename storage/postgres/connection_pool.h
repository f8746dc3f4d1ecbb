// ConnectionPool: at most `size` PgConnections to one database, opened on demand and reused.
//
// Acquire() hands out a Lease (exclusive use of one connection until the Lease is destroyed),
// waiting while all `size` connections are leased. A connection found broken when its lease
// ends is closed instead of returned, so the next Acquire() opens a fresh one: that is how the
// store gets over a PostgreSQL restart.
//
// Thread safety: Acquire() may be called from any number of threads.
#ifndef SPRUNG_STORAGE_POSTGRES_CONNECTION_POOL_H_
#define SPRUNG_STORAGE_POSTGRES_CONNECTION_POOL_H_

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "absl/base/thread_annotations.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "storage/postgres/pg_connection.h"

namespace sprung::storage::pg {

class ConnectionPool {
 public:
  class Lease {
   public:
    Lease(ConnectionPool* pool, std::unique_ptr<PgConnection> conn)
        : pool_(pool), conn_(std::move(conn)) {}
    Lease(Lease&&) = default;
    Lease& operator=(Lease&&) = delete;
    ~Lease();
    PgConnection& operator*() const { return *conn_; }
    PgConnection* operator->() const { return conn_.get(); }
    // Close this connection when the lease ends even if libpq still thinks it is fine (e.g.
    // after an error that left it in an unknown state).
    void Discard() { discard_ = true; }

   private:
    ConnectionPool* pool_;
    std::unique_ptr<PgConnection> conn_;
    bool discard_ = false;
  };

  // REQUIRES: size >= 1.
  ConnectionPool(std::string conninfo, int size, std::chrono::seconds connect_timeout);

  // UNAVAILABLE when a new connection cannot be opened.
  absl::StatusOr<Lease> Acquire();

  // Closes every idle connection. Called after a connection error: when the server restarted,
  // the idle ones are dead too, though libpq only finds out when it next uses them.
  void DiscardIdle();

 private:
  bool CanAcquire() const ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_);
  void Return(std::unique_ptr<PgConnection> conn, bool discard);

  const std::string conninfo_;
  const int size_;
  const std::chrono::seconds connect_timeout_;
  absl::Mutex mu_;
  std::vector<std::unique_ptr<PgConnection>> idle_ ABSL_GUARDED_BY(mu_);
  int open_ ABSL_GUARDED_BY(mu_) = 0;  // idle + leased + being opened
};

}  // namespace sprung::storage::pg

#endif  // SPRUNG_STORAGE_POSTGRES_CONNECTION_POOL_H_
