# worker/sim: models, force elements, excitations, solver, metrics. No gRPC, no SQL.
add_subdirectory(excitation)
add_subdirectory(metrics)
add_subdirectory(benchmarks)
add_subdirectory(elements)
add_subdirectory(models)
add_subdirectory(solver)
add_subdirectory(analysis)
sprung_folder_library(sprung_sim LIBS sprung_sim_solver sprung_sim_models sprung_sim_elements
  sprung_sim_excitation sprung_sim_metrics sprung_sim_benchmarks sprung_common sprung_text Eigen3::Eigen)
