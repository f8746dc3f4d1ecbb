# The identification engine's I/O: sprung.v1 specs -> problems (spec_proto.h,
# virtual_iteration_spec.h), results and resume points as JSON, the HTML report.
sprung_folder_library(sprung_identification_io LIBS sprung_identification sprung_worker_service
  sprung_proto sprung_sim sprung_common sprung_text nlohmann_json::nlohmann_json
  TEST_LIBS sprung_cli_client sprung_identification_testing sprung_in_process_evaluator)
target_compile_definitions(sprung_identification_io_test PRIVATE
  SPRUNG_IDENTIFICATION_EXAMPLES="${CMAKE_SOURCE_DIR}/examples")
