sprung_folder_library(sprung_coordinator_service LIBS sprung_study sprung_dispatch sprung_storage_postgres sprung_worker_service sprung_proto gRPC::grpc++ gRPC::grpc++_reflection)
