sprung_folder_library(sprung_cli LIBS sprung_worker_service sprung_sim sprung_proto
  yaml-cpp nlohmann_json::nlohmann_json CLI11::CLI11)
add_executable(sprung main.cc)
target_link_libraries(sprung PRIVATE sprung_cli)
