# The build's version, source commit and build type, for every binary's --version. The commit
# is read at every build (not only at configure), and version_info.cc is rewritten only when
# it changes, so an unchanged tree recompiles nothing.
set(SPRUNG_VERSION_INFO ${CMAKE_CURRENT_BINARY_DIR}/version_info.cc)
add_custom_target(sprung_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${SPRUNG_VERSION_INFO}
    -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/write_version_info.cmake
  BYPRODUCTS ${SPRUNG_VERSION_INFO}
  VERBATIM)
add_library(sprung_version STATIC version.cc ${SPRUNG_VERSION_INFO})
add_dependencies(sprung_version sprung_version_info)
