sprung_folder_library(sprung_storage_memory
  LIBS sprung_storage nlohmann_json::nlohmann_json absl::synchronization
  TEST_LIBS sprung_storage_contract_test)
