# GrpcEvaluator: batches to a pool of sprung-worker processes (the coordinator).
sprung_folder_library(sprung_grpc_evaluator LIBS sprung_evaluator sprung_sim sprung_worker_service
  sprung_proto gRPC::grpc++ absl::synchronization)
