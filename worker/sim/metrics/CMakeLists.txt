sprung_folder_library(sprung_sim_metrics LIBS sprung_common Eigen3::Eigen)
