# Benchmarks: never run by ctest; scripts/bench builds and runs them and rewrites
# docs/performance.md.
# sprung_bench: Google Benchmark micro-benchmarks of one evaluation, in-process and via a worker.
add_executable(sprung_bench evaluate_bench.cc)
target_link_libraries(sprung_bench PRIVATE sprung_worker_service sprung_test_support
  benchmark::benchmark)
add_dependencies(sprung_bench sprung-worker)

# sprung_bench_suite: the figures of docs/performance.md (simulation, service overhead,
# coordinator limit, storage against Optuna, optimisers at small budgets).
add_executable(sprung_bench_suite suite_main.cc bench_util.cc line_process.cc sim_bench.cc
  accuracy_bench.cc
  service_bench.cc
  coordinator_bench.cc replicas_bench.cc storage_bench.cc optimiser_bench.cc)
target_link_libraries(sprung_bench_suite PRIVATE sprung_worker_service sprung_grpc_evaluator
  sprung_in_process_evaluator sprung_study sprung_storage_postgres sprung_storage_memory
  sprung_pg_testing sprung_test_support sprung_reliability_support
  sprung_cli_client sprung_coordinator_service sprung_bayesian GTest::gtest
  nlohmann_json::nlohmann_json)
target_compile_definitions(sprung_bench_suite PRIVATE
  SPRUNG_BENCH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(sprung_bench_suite sprung-worker sprung-coordinator)
# Built on request only (scripts/bench names it), so the default build and CI stay as they were.
set_target_properties(sprung_bench_suite PROPERTIES EXCLUDE_FROM_ALL TRUE)

# sprung_bench_pagmo: optimiser quality against pagmo2 at equal budgets. Built only where
# pagmo is installed (scripts/bench installs Debian's libpagmo-dev); the product never links it.
find_package(pagmo QUIET)
if(pagmo_FOUND)
  add_executable(sprung_bench_pagmo pagmo_compare.cc bench_util.cc)
  target_link_libraries(sprung_bench_pagmo PRIVATE Pagmo::pagmo sprung_algorithms
    sprung_sim_benchmarks sprung_worker_service)
  set_target_properties(sprung_bench_pagmo PROPERTIES EXCLUDE_FROM_ALL TRUE)
endif()
