# TLS credentials and bearer tokens for every gRPC server and client of Sprung.
sprung_folder_library(sprung_security LIBS absl::status absl::statusor absl::strings gRPC::grpc++
  TEST_LIBS sprung_test_support)
