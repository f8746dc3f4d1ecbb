# Multi-process tests: real sprung-worker and sprung processes on loopback ports.

# Client stubs for grpc.health.v1 (Debian ships the health server but not its .proto).
set(HEALTH_GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(HEALTH_OUT ${HEALTH_GEN}/grpc/health/v1/health)
get_target_property(SPRUNG_GRPC_CPP_PLUGIN gRPC::grpc_cpp_plugin LOCATION)
add_custom_command(
  OUTPUT ${HEALTH_OUT}.pb.cc ${HEALTH_OUT}.pb.h ${HEALTH_OUT}.grpc.pb.cc ${HEALTH_OUT}.grpc.pb.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${HEALTH_GEN}
  COMMAND protobuf::protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR}/support/proto
    --cpp_out=${HEALTH_GEN} --grpc_out=${HEALTH_GEN}
    --plugin=protoc-gen-grpc=${SPRUNG_GRPC_CPP_PLUGIN}
    ${CMAKE_CURRENT_SOURCE_DIR}/support/proto/grpc/health/v1/health.proto
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/proto/grpc/health/v1/health.proto protobuf::protoc
  COMMENT "protoc grpc/health/v1/health.proto")

# sprung_test_support: child processes, free ports, built-binary paths, a worker process,
# a health client. Reused by every multi-process test and by bench/.
file(GLOB SPRUNG_TEST_SUPPORT_SRCS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cc)
add_library(sprung_test_support STATIC ${SPRUNG_TEST_SUPPORT_SRCS}
  ${HEALTH_OUT}.pb.cc ${HEALTH_OUT}.grpc.pb.cc)
set_source_files_properties(${HEALTH_OUT}.pb.cc ${HEALTH_OUT}.grpc.pb.cc
  PROPERTIES COMPILE_OPTIONS "-Wno-pedantic;-Wno-error")
target_include_directories(sprung_test_support PUBLIC ${HEALTH_GEN})
target_compile_definitions(sprung_test_support PRIVATE
  SPRUNG_DEFAULT_BUILD_DIR="${CMAKE_BINARY_DIR}" SPRUNG_DEFAULT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(sprung_test_support PUBLIC absl::status absl::statusor absl::strings
  absl::time protobuf::libprotobuf gRPC::grpc++ sprung_proto)

sprung_test(sprung_worker_loopback_test SOURCES worker_loopback_test.cc
  LIBS sprung_test_support sprung_worker_service)
add_dependencies(sprung_worker_loopback_test sprung-worker)

sprung_test(sprung_cli_process_test SOURCES cli_test.cc
  LIBS sprung_test_support sprung_worker_service nlohmann_json::nlohmann_json)
add_dependencies(sprung_cli_process_test sprung sprung-worker sprung-coordinator)

# Studies end to end: real PostgreSQL, two real workers, the real coordinator.
sprung_test(sprung_study_integration_test SOURCES study_integration_test.cc
  LIBS sprung_test_support sprung_cli sprung_algorithms sprung_storage_postgres sprung_pg_testing)
add_dependencies(sprung_study_integration_test sprung-coordinator sprung-worker)

# Fault injection (docs/reliability.md): each test starts its own PostgreSQL, workers and
# coordinator through tests/support/reliability, and hurts them.
add_library(sprung_reliability_support STATIC
  support/reliability/study_cluster.cc support/reliability/study_checks.cc
  support/reliability/identification_specs.cc support/reliability/replicas.cc)
target_link_libraries(sprung_reliability_support PUBLIC sprung_test_support sprung_cli_client
  sprung_proto sprung_storage_postgres sprung_pg_testing sprung_identification
  sprung_identification_testing)

sprung_test(sprung_reliability_worker_faults_test SOURCES reliability_worker_faults_test.cc
  LIBS sprung_reliability_support)
add_dependencies(sprung_reliability_worker_faults_test sprung-coordinator sprung-worker)

sprung_test(sprung_reliability_database_faults_test SOURCES reliability_database_faults_test.cc
  LIBS sprung_reliability_support)
add_dependencies(sprung_reliability_database_faults_test sprung-coordinator sprung-worker)

sprung_test(sprung_reliability_coordinator_faults_test
  SOURCES reliability_coordinator_faults_test.cc LIBS sprung_reliability_support)
add_dependencies(sprung_reliability_coordinator_faults_test sprung-coordinator sprung-worker)

# Coordinator replicas on one PostgreSQL: leases, takeover, fencing, placement
# (docs/operations.md, "Several coordinators").
sprung_test(sprung_coordinator_replicas_test
  SOURCES coordinator_replicas_test.cc LIBS sprung_reliability_support)
add_dependencies(sprung_coordinator_replicas_test sprung-coordinator sprung-worker)
sprung_test(sprung_coordinator_replicas_mixed_test
  SOURCES coordinator_replicas_mixed_test.cc LIBS sprung_reliability_support)
add_dependencies(sprung_coordinator_replicas_mixed_test sprung-coordinator sprung-worker)

sprung_test(sprung_reliability_bad_input_test SOURCES reliability_bad_input_test.cc
  LIBS sprung_reliability_support)
add_dependencies(sprung_reliability_bad_input_test sprung-coordinator sprung-worker sprung)

# deploy/: compose file, Kubernetes manifests and Dockerfile checked for consistency.
sprung_test(sprung_deploy_test SOURCES deploy_manifests_test.cc LIBS sprung_test_support yaml-cpp)

# Offline analyses through the real binary: doe design/analyze, topsis, sweep.
sprung_test(sprung_cli_analysis_test SOURCES cli_analysis_test.cc
  LIBS sprung_test_support nlohmann_json::nlohmann_json)
add_dependencies(sprung_cli_analysis_test sprung)

# Load (docs/reliability.md): 20 studies, 50 watchers, a slow and a stalled watcher, the
# coordinator's memory.
sprung_test(sprung_reliability_load_test SOURCES reliability_load_test.cc
  LIBS sprung_reliability_support)
add_dependencies(sprung_reliability_load_test sprung-coordinator sprung-worker)

# The HTTP port, the dashboard in headless Chromium and `sprung report` (docs/dashboard.md).
sprung_test(sprung_dashboard_test SOURCES dashboard_test.cc
  LIBS sprung_reliability_support sprung_study_view sprung_storage_postgres)
add_dependencies(sprung_dashboard_test sprung-coordinator sprung-worker sprung sprung_web)

# The study types beyond search (weighting, DOE, sweep + TOPSIS, validation) on one cluster.
sprung_test(sprung_study_types_test SOURCES study_types_test.cc
  LIBS sprung_reliability_support nlohmann_json::nlohmann_json)
add_dependencies(sprung_study_types_test sprung sprung-coordinator sprung-worker)

# Security (docs/security.md): TLS, mutual TLS to the workers, bearer tokens, owners.
sprung_test(sprung_security_process_test SOURCES security_test.cc
  LIBS sprung_test_support sprung_cli sprung_study_view sprung_pg_testing)
add_dependencies(sprung_security_process_test sprung sprung-coordinator sprung-worker)

# Identification studies through the coordinator (docs/identification.md) on one cluster.
sprung_test(sprung_identification_study_test SOURCES identification_study_test.cc
  LIBS sprung_reliability_support sprung_identification sprung_identification_io
  sprung_in_process_evaluator nlohmann_json::nlohmann_json)
add_dependencies(sprung_identification_study_test sprung sprung-coordinator sprung-worker)
# The two tests that compare the study with the in-process loop, once more as on a CPU without
# FMA and AVX2: glibc's libm then takes other code paths, and the last bits of every simulation
# change (docs/reliability.md, "Determinism"). The study must still equal the loop run under
# the same libm.
gtest_discover_tests(sprung_identification_study_test DISCOVERY_TIMEOUT 60
  TEST_PREFIX "sprung_identification_study_test.no_fma."
  TEST_FILTER "IdentificationStudy.StoresEvery*:IdentificationStudy.AKilledCoordinator*"
  PROPERTIES ENVIRONMENT "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA")

# `sprung identify` offline on the example spec and its independent record.
sprung_test(sprung_cli_identify_test SOURCES cli_identify_test.cc
  LIBS sprung_test_support nlohmann_json::nlohmann_json)
add_dependencies(sprung_cli_identify_test sprung)

# Issue 16's table in CI: `sprung identify` on the twelve independent scipy records.
sprung_test(sprung_identification_cases_test SOURCES identification_cases_test.cc
  LIBS sprung_test_support nlohmann_json::nlohmann_json)
add_dependencies(sprung_identification_cases_test sprung)

# `sprung iterate` offline on the example spec and its independent record.
sprung_test(sprung_cli_iterate_test SOURCES cli_iterate_test.cc
  LIBS sprung_test_support nlohmann_json::nlohmann_json)
add_dependencies(sprung_cli_iterate_test sprung)

# The determinism contract (docs/reliability.md, "Determinism"): same bits on one machine, a
# stated tolerance across CPU feature sets.
sprung_test(sprung_determinism_test SOURCES determinism_test.cc
  LIBS sprung_test_support nlohmann_json::nlohmann_json)
add_dependencies(sprung_determinism_test sprung sprung-worker)

# Every command README's "Using it" and docs/cli.md print, run as printed on a real cluster.
sprung_test(sprung_doc_commands_test SOURCES doc_commands_test.cc
  LIBS sprung_reliability_support)
add_dependencies(sprung_doc_commands_test sprung sprung-worker sprung-coordinator sprung_web)

# Every spec under examples/: loaded, its files resolved, the short ones run (the long ones
# submitted and cancelled; their figures are in docs/).
sprung_test(sprung_examples_test SOURCES examples_test.cc LIBS sprung_reliability_support yaml-cpp)
add_dependencies(sprung_examples_test sprung sprung-worker sprung-coordinator)

# The built-in models written as definitions (models/*.yaml) against their compiled topologies.
sprung_test(sprung_defined_models_test SOURCES defined_models_test.cc
  LIBS sprung_test_support sprung_cli_client sprung_worker_service sprung_sim)

# docs/cli.md's help blocks against every verb's --help, and the bash completion script.
sprung_test(sprung_cli_reference_test SOURCES cli_reference_test.cc LIBS sprung_test_support)
add_dependencies(sprung_cli_reference_test sprung)

# Dependencies point one way: no server-side library includes or links the CLI.
sprung_test(sprung_layering_test SOURCES layering_test.cc LIBS sprung_test_support)
