add_subdirectory(algorithms)
add_subdirectory(analysis)
add_subdirectory(dispatch)
add_subdirectory(identification)
add_subdirectory(study)
add_subdirectory(service)
add_subdirectory(metrics)
add_subdirectory(metered_store)
add_subdirectory(http)

add_executable(sprung-coordinator main.cc)
target_link_libraries(sprung-coordinator PRIVATE sprung_coordinator_service sprung_http
  sprung_metered_store
  sprung_grpc_evaluator sprung_version)
