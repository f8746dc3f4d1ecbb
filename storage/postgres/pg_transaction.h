// Transaction: RAII BEGIN ... COMMIT on a PgConnection. Rolls back in its destructor unless
// Commit() succeeded, so every early `return status;` leaves nothing half-written.
//
//   Transaction txn(conn);
//   SPRUNG_RETURN_IF_ERROR(txn.Begin());
//   SPRUNG_RETURN_IF_ERROR(conn.Exec(kInsertFoo, {...}).status());
//   return txn.Commit();
//
// REQUIRES: the connection outlives the transaction and runs nothing else meanwhile.
#ifndef SPRUNG_STORAGE_POSTGRES_PG_TRANSACTION_H_
#define SPRUNG_STORAGE_POSTGRES_PG_TRANSACTION_H_

#include "absl/status/status.h"
#include "storage/postgres/pg_connection.h"

namespace sprung::storage::pg {

class Transaction {
 public:
  explicit Transaction(PgConnection& conn) : conn_(conn) {}
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  absl::Status Begin();
  // After an error the transaction is over either way (committed or not: when the connection
  // drops during COMMIT the outcome is unknown, which is why every write is idempotent).
  absl::Status Commit();

 private:
  PgConnection& conn_;
  bool open_ = false;
};

}  // namespace sprung::storage::pg

#endif  // SPRUNG_STORAGE_POSTGRES_PG_TRANSACTION_H_
