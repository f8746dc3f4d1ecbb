sprung_folder_library(sprung_sim_benchmarks LIBS sprung_common Eigen3::Eigen)
