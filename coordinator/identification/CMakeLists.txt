# Model identification from measured records (docs/identification.md): fit, diagnose the
# residual, add the missing effect, refit; virtual iteration of inputs. Runs through the
# Evaluator seam (in-process or on workers).
sprung_folder_library(sprung_identification LIBS sprung_evaluator sprung_algorithms sprung_sim sprung_worker_service sprung_proto
  sprung_common sprung_text Eigen3::Eigen nlohmann_json::nlohmann_json
  TEST_LIBS sprung_cli_client sprung_in_process_evaluator)
target_compile_definitions(sprung_identification_test PRIVATE
  SPRUNG_IDENTIFICATION_EXAMPLES="${CMAKE_SOURCE_DIR}/examples")
