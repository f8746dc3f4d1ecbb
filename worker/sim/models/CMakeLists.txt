# Models need the element registry and the benchmark problems; excitations and metrics are
# applied by the solver and evaluate layers above.
sprung_folder_library(sprung_sim_models LIBS sprung_sim_elements sprung_sim_benchmarks sprung_common sprung_text Eigen3::Eigen)
