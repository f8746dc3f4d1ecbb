// The SQL files of storage/postgres/migrations, compiled into the binary by
// embed_migrations.cmake (the definitions live in the generated embedded_migrations.cc).
#ifndef SPRUNG_STORAGE_POSTGRES_EMBEDDED_MIGRATIONS_H_
#define SPRUNG_STORAGE_POSTGRES_EMBEDDED_MIGRATIONS_H_

#include <cstddef>

namespace sprung::storage::pg {

struct EmbeddedSqlFile {
  const char* file_name;  // "001_initial_schema.sql"
  const char* sql;        // NUL-terminated contents
  std::size_t size;       // bytes, without the terminating NUL
};

// Sorted by file name.
extern const EmbeddedSqlFile kEmbeddedMigrations[];
extern const int kEmbeddedMigrationCount;

}  // namespace sprung::storage::pg

#endif  // SPRUNG_STORAGE_POSTGRES_EMBEDDED_MIGRATIONS_H_
