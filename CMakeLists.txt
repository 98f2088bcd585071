cmake_minimum_required(VERSION 3.25)
project(stwo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ccache, where installed, makes rebuilds of several checkouts cheap.
find_program(STWO_CCACHE ccache)
if(STWO_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${STWO_CCACHE})
endif()

option(STWO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STWO_BUILD_BENCH "Build the Google Benchmark suite" ON)

find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.0 REQUIRED)
find_package(Threads REQUIRED)

option(STWO_NATIVE "Tune for this machine's CPU (-march=native)" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# No fused multiply-add contraction: results are then the same bit for bit
# whatever vector width the compiler picks, so runs stay reproducible.
add_compile_options(-ffp-contract=off)
if(STWO_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native STWO_HAS_MARCH_NATIVE)
  if(STWO_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()

add_library(stwo_core
  src/stwo/model/radio.cpp
  src/stwo/model/los_grid.cpp
  src/stwo/model/optical.cpp
  src/stwo/model/world.cpp
  src/stwo/model/default_scenario.cpp
  src/stwo/model/generator.cpp
  src/stwo/search/heuristic.cpp
  src/stwo/search/planners.cpp
  src/stwo/eval/metrics.cpp
  src/stwo/eval/evaluate.cpp
  src/stwo/io/files.cpp
  src/stwo/io/scenario_io.cpp
  src/stwo/io/result_io.cpp
  src/stwo/sweep/sweep.cpp)
target_include_directories(stwo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(stwo_core PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(stwo_core PUBLIC STWO_VERSION="${PROJECT_VERSION}")

add_library(stwo_cli_lib
  src/cli/app.cpp
  src/cli/common.cpp
  src/cli/progress.cpp
  src/cli/cmd_scenario.cpp
  src/cli/cmd_plan.cpp
  src/cli/cmd_compare.cpp
  src/cli/cmd_check.cpp
  src/cli/cmd_generate.cpp
  src/cli/cmd_sweep.cpp
  src/cli/cmd_reproduce.cpp)
target_link_libraries(stwo_cli_lib PUBLIC stwo_core CLI11::CLI11)
# `stwo reproduce` runs the figure and report script from the source tree
# (override with the STWO_TOOLS_DIR environment variable).
target_compile_definitions(stwo_cli_lib PRIVATE STWO_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tools")

add_executable(stwo src/cli/main.cpp)
target_link_libraries(stwo PRIVATE stwo_cli_lib)
# The CLI binary lands at build/stwo whatever the generator's layout.
set_target_properties(stwo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(STWO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STWO_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is skipped")
  endif()
endif()
