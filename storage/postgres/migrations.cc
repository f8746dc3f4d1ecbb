#include "storage/postgres/migrations.h"

#include <algorithm>
#include <cstdlib>
#include <map>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "storage/postgres/embedded_migrations.h"
#include "storage/postgres/pg_transaction.h"
#include "storage/postgres/queries.h"

namespace sprung::storage::pg {
namespace {

// version -> file name, as recorded in the database.
absl::StatusOr<std::map<int, std::string>> Recorded(PgConnection& conn) {
  SPRUNG_ASSIGN_OR_RETURN(PgResult rows, conn.Exec(kListMigrations));
  std::map<int, std::string> out;
  for (int i = 0; i < rows.rows(); ++i) {
    out[static_cast<int>(rows.Int(i, 0))] = std::string(rows.Text(i, 1));
  }
  return out;
}

// Refuses a database that knows migrations we don't, or knows ours under other names.
absl::Status CheckCompatible(const std::map<int, std::string>& recorded,
                             const std::vector<Migration>& known) {
  for (const auto& [version, name] : recorded) {
    auto it = std::find_if(known.begin(), known.end(),
                           [&](const Migration& m) { return m.version == version; });
    if (it == known.end()) {
      return absl::FailedPreconditionError(
          absl::StrCat("the database has migration ", name,
                       " which this binary does not know: it was "
                       "migrated by a newer Sprung; run that release or a newer one"));
    }
    if (it->name != name) {
      return absl::FailedPreconditionError(absl::StrCat("migration ", version, " is recorded as ",
                                                        name, " but this binary has ", it->name));
    }
  }
  return absl::OkStatus();
}

absl::Status ApplyLocked(PgConnection& conn, const std::vector<Migration>& known) {
  SPRUNG_RETURN_IF_ERROR(conn.Exec(kCreateMigrationsTable).status());
  SPRUNG_ASSIGN_OR_RETURN(auto recorded, Recorded(conn));
  SPRUNG_RETURN_IF_ERROR(CheckCompatible(recorded, known));
  for (const Migration& migration : known) {
    if (recorded.contains(migration.version)) continue;
    Transaction txn(conn);
    SPRUNG_RETURN_IF_ERROR(txn.Begin());
    SPRUNG_RETURN_IF_ERROR(conn.ExecScript(migration.name.c_str(), migration.sql));
    SPRUNG_RETURN_IF_ERROR(
        conn.Exec(kRecordMigration, {Param::Int(migration.version), Param::Text(migration.name)})
            .status());
    SPRUNG_RETURN_IF_ERROR(txn.Commit());
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::vector<Migration>> EmbeddedMigrations() {
  std::vector<Migration> out;
  for (int i = 0; i < kEmbeddedMigrationCount; ++i) {
    const EmbeddedSqlFile& file = kEmbeddedMigrations[i];
    char* end = nullptr;
    const long version = std::strtol(file.file_name, &end, 10);
    if (end == file.file_name || *end != '_' || version <= 0) {
      return absl::InternalError(
          absl::StrCat("migration file ", file.file_name, " is not named NNN_name.sql"));
    }
    out.push_back(Migration{static_cast<int>(version), file.file_name, file.sql});
  }
  std::sort(out.begin(), out.end(),
            [](const Migration& a, const Migration& b) { return a.version < b.version; });
  for (size_t i = 1; i < out.size(); ++i) {
    if (out[i].version == out[i - 1].version) {
      return absl::InternalError(
          absl::StrCat("migrations ", out[i - 1].name, " and ", out[i].name, " share a version"));
    }
  }
  return out;
}

absl::StatusOr<int> ApplyMigrations(PgConnection& conn) {
  SPRUNG_ASSIGN_OR_RETURN(std::vector<Migration> known, EmbeddedMigrations());
  SPRUNG_RETURN_IF_ERROR(conn.Exec(kMigrationLock).status());
  absl::Status applied = ApplyLocked(conn, known);
  // Session-level lock: released here, or by the server if this connection dies.
  absl::Status unlocked = conn.Exec(kMigrationUnlock).status();
  SPRUNG_RETURN_IF_ERROR(applied);
  SPRUNG_RETURN_IF_ERROR(unlocked);
  return known.back().version;
}

absl::StatusOr<int> CheckSchemaIsCurrent(PgConnection& conn) {
  SPRUNG_ASSIGN_OR_RETURN(std::vector<Migration> known, EmbeddedMigrations());
  SPRUNG_ASSIGN_OR_RETURN(PgResult exists, conn.Exec(kMigrationsTableExists));
  std::map<int, std::string> recorded;
  if (exists.Text(0, 0) == "t") {
    SPRUNG_ASSIGN_OR_RETURN(recorded, Recorded(conn));
  }
  SPRUNG_RETURN_IF_ERROR(CheckCompatible(recorded, known));
  if (recorded.size() != known.size()) {
    return absl::FailedPreconditionError(
        absl::StrCat("the database schema is at ", recorded.size(), " of ", known.size(),
                     " migrations and Options::apply_migrations is false"));
  }
  return known.back().version;
}

}  // namespace sprung::storage::pg
