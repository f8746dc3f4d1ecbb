sprung_folder_library(sprung_sim_elements LIBS sprung_common Eigen3::Eigen)
