cmake_minimum_required(VERSION 3.25)
project(sprung VERSION 0.1.0 LANGUAGES CXX)

# One project; every folder is one library with its unit tests beside it.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter)
option(SPRUNG_WERROR "Treat warnings as errors" ON)
if(SPRUNG_WERROR)
  add_compile_options(-Werror)
endif()
# GCC 12 at -O3 (Release) reports -Wrestrict on `"literal" + std::string` inside libstdc++'s
# own string code, a known false positive of that release (fixed in GCC 13); it stopped the
# Release image build of deploy/Dockerfile.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

find_package(Threads REQUIRED)
find_package(absl REQUIRED)
find_package(Protobuf REQUIRED)
find_package(gRPC REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_package(PostgreSQL REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(benchmark REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(spdlog REQUIRED)
find_package(NLopt REQUIRED)

include(CTest)
include(GoogleTest)
enable_testing()

include_directories(${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})

# sprung_test(NAME SOURCES... LIBS ...) adds a GoogleTest binary registered with ctest.
function(sprung_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  # Tests are named "<binary>.<Suite>.<Test>" so `ctest -R sprung_study` selects a binary.
  # Test support finds the build and source trees from paths compiled into it.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${name}.")
endfunction()

# sprung_folder_library(NAME LIBS ...) builds every non-test .cc in the calling folder into a
# static library NAME, and every *_test.cc into NAME_test registered with ctest.
function(sprung_folder_library name)
  cmake_parse_arguments(L "" "" "LIBS;TEST_LIBS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
  list(FILTER srcs EXCLUDE REGEX "_test\\.cc$")
  list(FILTER srcs EXCLUDE REGEX "/main\\.cc$")
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_link_libraries(${name} PUBLIC ${L_LIBS})
  else()
    add_library(${name} INTERFACE)
    target_link_libraries(${name} INTERFACE ${L_LIBS})
  endif()
  if(tests)
    sprung_test(${name}_test SOURCES ${tests} LIBS ${name} ${L_TEST_LIBS})
  endif()
endfunction()

add_subdirectory(proto)
add_subdirectory(common)
add_subdirectory(storage)
add_subdirectory(coordinator)
add_subdirectory(worker)
add_subdirectory(cli)
add_subdirectory(web)
add_subdirectory(tests)
add_subdirectory(fuzz)
add_subdirectory(bench)
