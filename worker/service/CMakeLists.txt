# worker/service: proto <-> sim conversions, the absl -> grpc status helper, the Simulator
# service. Boost provides the thread pool that keeps simulation off gRPC's callback threads.
sprung_folder_library(sprung_worker_service LIBS sprung_sim sprung_proto sprung_common sprung_version
  gRPC::grpc++ gRPC::grpc++_reflection absl::synchronization Boost::headers Threads::Threads)
