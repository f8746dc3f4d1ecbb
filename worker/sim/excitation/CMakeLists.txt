sprung_folder_library(sprung_sim_excitation LIBS sprung_common Eigen3::Eigen)
