# sprung_bench: Google Benchmark binary, not run by ctest; bench/run builds and runs it and
# records the figures in docs/performance.md.
add_executable(sprung_bench evaluate_bench.cc)
target_link_libraries(sprung_bench PRIVATE sprung_worker_service sprung_test_support
  benchmark::benchmark)
add_dependencies(sprung_bench sprung-worker)
