sprung_folder_library(sprung_sim_elements LIBS sprung_common sprung_text Eigen3::Eigen)
