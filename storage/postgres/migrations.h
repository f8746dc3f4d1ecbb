// Schema migrations: the embedded migrations/NNN_name.sql files, applied in order.
//
// Each migration runs in its own transaction together with its row in schema_migrations, so it
// is applied completely or not at all. The whole run holds a PostgreSQL advisory lock: when two
// processes start against the same database at once, the second waits and then finds
// everything applied.
#ifndef SPRUNG_STORAGE_POSTGRES_MIGRATIONS_H_
#define SPRUNG_STORAGE_POSTGRES_MIGRATIONS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "storage/postgres/pg_connection.h"

namespace sprung::storage::pg {

struct Migration {
  int version = 0;   // NNN of the file name
  std::string name;  // the file name, "001_initial_schema.sql"
  const char* sql = nullptr;
};

// The embedded migrations sorted by version. INTERNAL when two share a version or a file name
// does not start with a number (a build mistake, caught by the first test).
absl::StatusOr<std::vector<Migration>> EmbeddedMigrations();

// Applies every embedded migration not yet recorded; returns the schema version afterwards.
// FAILED_PRECONDITION when the database records a migration this binary does not know (it was
// migrated by a newer release) or one whose file name differs.
absl::StatusOr<int> ApplyMigrations(PgConnection& conn);

// The schema version without changing anything; FAILED_PRECONDITION unless it is exactly the
// version of the newest embedded migration.
absl::StatusOr<int> CheckSchemaIsCurrent(PgConnection& conn);

}  // namespace sprung::storage::pg

#endif  // SPRUNG_STORAGE_POSTGRES_MIGRATIONS_H_
