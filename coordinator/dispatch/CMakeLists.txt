# The Evaluator seam (evaluator.h) and the automatic batch size it documents: what a study or
# the identification engine needs to have candidates evaluated, without gRPC. The evaluators
# live in subfolders, each its own target, so a library that only calls an Evaluator links
# neither.
sprung_folder_library(sprung_evaluator LIBS sprung_sim absl::status absl::statusor)
add_subdirectory(in_process)
add_subdirectory(grpc)
