# TLS credentials and bearer tokens for every gRPC server and client of Sprung.
sprung_folder_library(sprung_security LIBS sprung_common absl::status absl::statusor absl::strings gRPC::grpc++ CLI11::CLI11
  TEST_LIBS sprung_test_support)
