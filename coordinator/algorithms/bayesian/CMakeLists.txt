sprung_folder_library(sprung_bayesian LIBS sprung_algorithms NLopt::nlopt Eigen3::Eigen TEST_LIBS sprung_sim_benchmarks)
