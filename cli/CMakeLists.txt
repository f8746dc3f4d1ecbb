# cli/client: what other programs reuse (the Studies client, YAML/JSON spec files -> protobuf).
add_subdirectory(client)
sprung_folder_library(sprung_cli LIBS sprung_cli_client sprung_worker_service sprung_sim
  sprung_proto sprung_proto_json sprung_analysis sprung_identification sprung_identification_io
  sprung_in_process_evaluator sprung_version yaml-cpp nlohmann_json::nlohmann_json CLI11::CLI11)
# `sprung report` (cli/report_verb.cc) builds its page with the dashboard's view code.
target_link_libraries(sprung_cli PUBLIC sprung_study_view)
add_executable(sprung main.cc)
target_link_libraries(sprung PRIVATE sprung_cli sprung_version)
