# PostgresStudyStore (libpq). The migrations/*.sql files are embedded at build time.
file(GLOB sprung_migration_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/migrations/*.sql)
set(sprung_embedded_migrations ${CMAKE_CURRENT_BINARY_DIR}/embedded_migrations.cc)
add_custom_command(
  OUTPUT ${sprung_embedded_migrations}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${sprung_embedded_migrations}
          -DSQL_DIR=${CMAKE_CURRENT_SOURCE_DIR}/migrations
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_migrations.cmake
  DEPENDS ${sprung_migration_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_migrations.cmake
  COMMENT "Embedding storage/postgres/migrations/*.sql"
  VERBATIM)

sprung_folder_library(sprung_storage_postgres
  LIBS sprung_storage PostgreSQL::PostgreSQL nlohmann_json::nlohmann_json
       absl::synchronization absl::strings
  TEST_LIBS sprung_pg_testing sprung_storage_contract_test)
target_sources(sprung_storage_postgres PRIVATE ${sprung_embedded_migrations})

add_subdirectory(testing)
