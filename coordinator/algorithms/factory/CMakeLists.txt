# Builds any algorithm by name: the one place that knows every algorithm library, so the
# libraries themselves (sprung_algorithms, sprung_bayesian) need not know each other.
sprung_folder_library(sprung_algorithm_factory LIBS sprung_algorithms sprung_bayesian sprung_text
  TEST_LIBS sprung_sim_benchmarks)
