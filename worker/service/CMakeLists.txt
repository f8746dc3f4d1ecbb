sprung_folder_library(sprung_worker_service LIBS sprung_sim sprung_proto gRPC::grpc++ gRPC::grpc++_reflection)
