add_subdirectory(sim)
add_subdirectory(service)

add_executable(sprung-worker main.cc)
target_link_libraries(sprung-worker PRIVATE sprung_worker_service sprung_security sprung_version)
