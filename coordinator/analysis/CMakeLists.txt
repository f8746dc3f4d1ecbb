# Offline analyses of the quarter-car rig DOE and sports car TOPSIS papers (docs/references.md, 003
# and 004): TOPSIS (with entropy and AHP weights), designed experiments (full factorial, Latin
# hypercube, regression with ANOVA, response optimiser) and one-at-a-time sweeps. Plain,
# deterministic libraries; boost/math is header-only.
sprung_folder_library(sprung_analysis LIBS sprung_common sprung_text sprung_algorithms Eigen3::Eigen
  Boost::headers nlohmann_json::nlohmann_json)
target_compile_definitions(sprung_analysis_test PRIVATE
  SPRUNG_ANALYSIS_TESTDATA="${CMAKE_CURRENT_SOURCE_DIR}/testdata")
