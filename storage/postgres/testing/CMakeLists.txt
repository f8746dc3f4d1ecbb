# sprung_pg_testing: LocalPostgres, a throw-away PostgreSQL server for tests (this folder's
# tests and the multi-process tests in tests/).
sprung_folder_library(sprung_pg_testing
  LIBS sprung_common PostgreSQL::PostgreSQL absl::strings absl::str_format)
