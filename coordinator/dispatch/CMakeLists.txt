sprung_folder_library(sprung_dispatch LIBS sprung_sim sprung_worker_service sprung_proto gRPC::grpc++ absl::synchronization)
