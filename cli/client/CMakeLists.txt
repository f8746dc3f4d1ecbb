sprung_folder_library(sprung_cli_client LIBS sprung_proto sprung_common sprung_security gRPC::grpc++ yaml-cpp
  nlohmann_json::nlohmann_json absl::time)
