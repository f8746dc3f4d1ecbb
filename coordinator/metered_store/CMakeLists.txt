# MeteredStudyStore: the coordinator's StudyStore decorator that times every database write,
# counts stored evaluations into the metrics registry and writes the structured log lines
# about studies. A store concern, served by the HTTP port only through the registry.
sprung_folder_library(sprung_metered_store LIBS sprung_storage sprung_metrics spdlog::spdlog
  absl::strings TEST_LIBS sprung_storage_memory)
