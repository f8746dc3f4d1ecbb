sprung_folder_library(sprung_sim_metrics LIBS sprung_common sprung_text Eigen3::Eigen)
