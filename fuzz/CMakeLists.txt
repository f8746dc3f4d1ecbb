# Fuzz targets (docs/reliability.md, "Fuzzing"). Each target is one LLVMFuzzerTestOneInput in
# <name>_target.cc, built twice:
#   - always (g++ or clang) with replay_main.cc into sprung_fuzz_<name>_replay, which ctest
#     runs over the committed corpus and every fixed crash reproducer, so CI guards the fixes
#     without clang;
#   - with -DSPRUNG_FUZZ=ON (clang, -fsanitize=fuzzer-no-link,address,undefined in
#     CMAKE_CXX_FLAGS; scripts/fuzz configures build-fuzz so) into the libFuzzer binary
#     sprung_fuzz_<name>.
option(SPRUNG_FUZZ "Build the libFuzzer binaries (needs clang; see scripts/fuzz)" OFF)

# The coordinator's spec validation (BuildStudyPlan, plan_*.cc) without the rest of its service
# library, which also brings PostgreSQL storage that the target never touches.
file(GLOB SPRUNG_FUZZ_PLAN_SRCS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/coordinator/service/plan_*.cc)
list(FILTER SPRUNG_FUZZ_PLAN_SRCS EXCLUDE REGEX "_test\\.cc$")
add_library(sprung_fuzz_plan_builder STATIC ${SPRUNG_FUZZ_PLAN_SRCS})
target_link_libraries(sprung_fuzz_plan_builder PUBLIC sprung_study sprung_algorithms
  sprung_worker_service sprung_sim sprung_proto)
set(SPRUNG_FUZZ_LIBS_spec sprung_cli_client sprung_fuzz_plan_builder)
set(SPRUNG_FUZZ_LIBS_evaluate sprung_worker_service sprung_sim sprung_proto)
set(SPRUNG_FUZZ_LIBS_csv sprung_sim_excitation sprung_analysis)
set(SPRUNG_FUZZ_LIBS_definition sprung_sim)

foreach(name spec evaluate csv definition)
  add_executable(sprung_fuzz_${name}_replay ${name}_target.cc replay_main.cc)
  target_link_libraries(sprung_fuzz_${name}_replay PRIVATE ${SPRUNG_FUZZ_LIBS_${name}})
  add_test(NAME sprung_fuzz_replay.${name}
    COMMAND sprung_fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
      ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name})
  if(SPRUNG_FUZZ)
    add_executable(sprung_fuzz_${name} ${name}_target.cc)
    target_link_libraries(sprung_fuzz_${name} PRIVATE ${SPRUNG_FUZZ_LIBS_${name}})
    target_link_options(sprung_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
