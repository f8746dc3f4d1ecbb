# The coordinator's HTTP port (Boost.Beast): health, readiness, Prometheus metrics, the JSON
# API and the dashboard's files. view/ is what the dashboard and `sprung report` share.
add_subdirectory(view)
sprung_folder_library(sprung_http LIBS sprung_study_view sprung_proto_json sprung_metrics sprung_coordinator_service sprung_version
  sprung_grpc_evaluator sprung_storage Boost::headers Threads::Threads nlohmann_json::nlohmann_json absl::synchronization
  spdlog::spdlog
  TEST_LIBS sprung_storage_memory)
