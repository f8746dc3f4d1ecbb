#include "storage/postgres/connection_pool.h"

#include "common/status_macros.h"

namespace sprung::storage::pg {

ConnectionPool::Lease::~Lease() {
  if (conn_ != nullptr) pool_->Return(std::move(conn_), discard_);
}

ConnectionPool::ConnectionPool(std::string conninfo, int size, std::chrono::seconds connect_timeout)
    : conninfo_(std::move(conninfo)), size_(size), connect_timeout_(connect_timeout) {
  SPRUNG_CHECK(size_ >= 1);
}

absl::StatusOr<ConnectionPool::Lease> ConnectionPool::Acquire() {
  mu_.LockWhen(absl::Condition(this, &ConnectionPool::CanAcquire));
  if (!idle_.empty()) {
    std::unique_ptr<PgConnection> conn = std::move(idle_.back());
    idle_.pop_back();
    mu_.Unlock();
    return Lease(this, std::move(conn));
  }
  ++open_;  // reserve the slot, then connect without holding the lock (it can take seconds)
  mu_.Unlock();
  absl::StatusOr<std::unique_ptr<PgConnection>> conn =
      PgConnection::Connect(conninfo_, connect_timeout_);
  if (!conn.ok()) {
    absl::MutexLock lock(&mu_);
    --open_;
    return conn.status();
  }
  return Lease(this, std::move(*conn));
}

bool ConnectionPool::CanAcquire() const { return !idle_.empty() || open_ < size_; }

void ConnectionPool::DiscardIdle() {
  std::vector<std::unique_ptr<PgConnection>> stale;
  {
    absl::MutexLock lock(&mu_);
    stale.swap(idle_);
    open_ -= static_cast<int>(stale.size());
  }
  // `stale` closes them here, outside the lock.
}

void ConnectionPool::Return(std::unique_ptr<PgConnection> conn, bool discard) {
  const bool keep = !discard && !conn->broken();
  if (!keep) conn.reset();  // close outside the lock
  absl::MutexLock lock(&mu_);
  if (keep) {
    idle_.push_back(std::move(conn));
  } else {
    --open_;
  }
}

}  // namespace sprung::storage::pg
