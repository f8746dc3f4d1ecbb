# InProcessEvaluator: worker/sim on threads of this process (tests, the CLI's offline verbs).
sprung_folder_library(sprung_in_process_evaluator LIBS sprung_evaluator sprung_sim
  absl::synchronization)
