#include "storage/postgres/pg_transaction.h"

#include "storage/postgres/queries.h"

namespace sprung::storage::pg {

Transaction::~Transaction() {
  // A failed ROLLBACK means the connection is broken; the server then aborts the transaction
  // itself and the pool drops the connection, so the error has nowhere useful to go.
  if (open_ && !conn_.broken()) (void)conn_.Exec(kRollback);
}

absl::Status Transaction::Begin() {
  absl::Status status = conn_.Exec(kBegin).status();
  open_ = status.ok();
  return status;
}

absl::Status Transaction::Commit() {
  open_ = false;
  return conn_.Exec(kCommit).status();
}

}  // namespace sprung::storage::pg
