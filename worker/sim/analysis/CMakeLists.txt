# Analyses of single force elements (dynamic stiffness), independent of any vehicle model.
sprung_folder_library(sprung_sim_analysis LIBS sprung_sim_elements sprung_common)
