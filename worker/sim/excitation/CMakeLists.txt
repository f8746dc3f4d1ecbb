# The ISO 8608 test checks the road's PSD with the metrics library's Welch estimator.
sprung_folder_library(sprung_sim_excitation LIBS sprung_common sprung_text Eigen3::Eigen
  TEST_LIBS sprung_sim_metrics)
