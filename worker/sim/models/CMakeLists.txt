# Models need the element registry and the benchmark problems; excitations and metrics are
# applied by the solver and evaluate layers above. The built-in vehicles are the definitions in
# models/*.yaml, compiled in as text (builtin_definitions.h) and read with yaml-cpp.
sprung_folder_library(sprung_sim_models LIBS sprung_sim_elements sprung_sim_benchmarks sprung_common sprung_text Eigen3::Eigen yaml-cpp)
file(GLOB SPRUNG_MODEL_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/models/*.yaml)
set(SPRUNG_BUILTIN_DEFINITIONS ${CMAKE_CURRENT_BINARY_DIR}/builtin_definitions.cc)
add_custom_command(
  OUTPUT ${SPRUNG_BUILTIN_DEFINITIONS}
  COMMAND ${CMAKE_COMMAND} -DOUT=${SPRUNG_BUILTIN_DEFINITIONS} "-DFILES=${SPRUNG_MODEL_FILES}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_definitions.cmake
  DEPENDS ${SPRUNG_MODEL_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_definitions.cmake
    ${CMAKE_SOURCE_DIR}/cmake/write_if_changed.cmake
  COMMENT "embedding models/*.yaml"
  VERBATIM)
target_sources(sprung_sim_models PRIVATE ${SPRUNG_BUILTIN_DEFINITIONS})
