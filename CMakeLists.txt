cmake_minimum_required(VERSION 3.25)
project(stwo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code everywhere, so that every library can also go into
# the Python module (a shared object, python/).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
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
find_package(GDAL CONFIG REQUIRED)  # stwo import: OGR vector formats, PROJ reprojection

# Off by default, so that a build (and the Debian package) runs on any x86-64;
# `make run NATIVE=ON` turns it on. Results are the same bytes either way (-ffp-contract=off below).
option(STWO_NATIVE "Tune for this machine's CPU (-march=native)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)

# The command-line and test files compile as unity batches (below and in
# tests/CMakeLists.txt): CLI11, GoogleTest and nlohmann-json are header-only
# and cost tens of seconds in every file that includes them. OFF compiles each
# file alone (what a file must include then is checked too).
option(STWO_UNITY "Compile the command-line and test files in unity batches" ON)

# `make sanitize`: ASan + UBSan (float-cast-overflow is not part of gcc's
# "undefined"), stopping at the first report so that ctest fails on it.
option(STWO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(STWO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
# `make tsan`: ThreadSanitizer over the tests that run two threads (the
# kept worker, split DP layers, table rows, World lists, sweeps, NC).
option(STWO_TSAN "Build with ThreadSanitizer" OFF)
if(STWO_TSAN)
  if(STWO_SANITIZE)
    message(FATAL_ERROR "STWO_TSAN and STWO_SANITIZE cannot be combined (one sanitizer runtime per build)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# `make fuzz`: libFuzzer harnesses in fuzz/ (clang); the library gets the
# fuzzer's coverage instrumentation.
option(STWO_FUZZ "Build the libFuzzer harnesses (fuzz/, clang only)" OFF)
if(STWO_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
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

# The library layers, bottom up (cmake/layers.cmake; docs/ARCHITECTURE.md).
include(GNUInstallDirs)
include(cmake/layers.cmake)
stwo_layer(stwo_model DIR src/stwo/model
  FILES scenario.hpp rng.hpp parallel.hpp plan.hpp radio.cpp radio.hpp geometry.cpp geometry.hpp geometry_exact.hpp
        los_grid.cpp los_grid.hpp optical.cpp optical.hpp world.cpp world.hpp default_scenario.cpp
        default_scenario.hpp generator.cpp generator.hpp validate.cpp validate.hpp metrics.cpp metrics.hpp
  PACKAGES nlohmann_json::nlohmann_json Threads::Threads)
# The installed headers live in include/stwo (cmake/install.cmake).
target_include_directories(stwo_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The headers need C++20 (std::span, std::bit_cast): a consumer of the installed library gets it too.
target_compile_features(stwo_model PUBLIC cxx_std_20)
target_compile_definitions(stwo_model PUBLIC STWO_VERSION="${PROJECT_VERSION}")
stwo_layer(stwo_search DIR src/stwo/search
  FILES method_registry.hpp cost_policy.hpp policies.hpp state_table.hpp state_space.hpp search.hpp stay_bound.hpp heuristic.cpp heuristic.hpp
        static_cost_to_go.cpp region_table.cpp region_table.hpp region_dp.hpp region_dp_beams.hpp region_dp_layers.hpp coarse_bound.cpp
        coarse_bound.hpp
        coarse_cache.cpp coarse_cache.hpp cost_to_go_cache.hpp planners.cpp planners.hpp spec_planner.cpp
        spec_planner.hpp memory_estimate.cpp memory_estimate.hpp bound.cpp bound.hpp order.cpp order.hpp
        negotiated.cpp negotiated.hpp
  USES stwo_model)
stwo_layer(stwo_eval DIR src/stwo/eval FILES evaluate.cpp evaluate.hpp metric_labels.hpp USES stwo_search)
stwo_layer(stwo_io DIR src/stwo/io
  FILES files.cpp files.hpp json_file.cpp json_file.hpp known_fields.cpp known_fields.hpp scenario_io.cpp
        scenario_io.hpp result_io.cpp result_io.hpp result_file.cpp result_file.hpp
  USES stwo_search)
stwo_layer(stwo_sweep DIR src/stwo/sweep
  FILES sweep.cpp sweep.hpp sweep_files.cpp sweep_files.hpp sweep_params.cpp sweep_stats.cpp shard_env.cpp
        shard_env.hpp
  USES stwo_io)
# `stwo import` (docs/FORMATS.md): the only part that needs GDAL.
stwo_layer(stwo_import DIR src/stwo/io
  FILES import_csv.cpp import_csv.hpp import_frame.cpp import_frame.hpp import_heights.cpp import_heights.hpp
        import_buildings.cpp import_buildings.hpp import_sites.cpp import_sites.hpp import_backhaul.cpp
        import_backhaul.hpp import_uavs.cpp import_uavs.hpp import_scenario.cpp import_scenario.hpp
  USES stwo_io PACKAGES GDAL::GDAL)
add_library(stwo_cli_lib
  src/cli/app.cpp
  src/cli/common.cpp
  src/cli/progress.cpp
  src/cli/geo_commands.cpp
  src/cli/cmd_scenario.cpp
  src/cli/cmd_plan.cpp
  src/cli/cmd_compare.cpp
  src/cli/cmd_check.cpp
  src/cli/cmd_generate.cpp
  src/cli/cmd_sweep.cpp
  src/cli/cmd_reproduce.cpp
  src/cli/cmd_bound.cpp
  src/cli/cmd_methods.cpp)
target_link_libraries(stwo_cli_lib PUBLIC stwo_run stwo_eval CLI11::CLI11)
# `stwo reproduce` runs the figure and report script from the source tree
# (override with the STWO_TOOLS_DIR environment variable).
target_compile_definitions(stwo_cli_lib PRIVATE STWO_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tools")

# Exports and the HTML report (docs/FORMATS.md, §11): PROJ turns local metres into
# lon/lat, GDAL's CPL escapes CSV fields and XML text.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STWO_PROJ REQUIRED IMPORTED_TARGET proj)
include(cmake/report_assets.cmake)
# The report page needs neither GDAL nor PROJ: its own layer, which the
# planning service (stwo serve, in the GDAL-free stwo binary) serves too.
stwo_layer(stwo_report DIR src/stwo/report FILES report.cpp report.hpp report_data.cpp USES stwo_eval stwo_io)
stwo_embed_report_assets(stwo_report)
stwo_layer(stwo_export DIR src/stwo/io
  FILES export.hpp export_common.cpp export_common.hpp export_text.cpp export_geo.cpp
  USES stwo_report PRIVATE_PACKAGES PkgConfig::STWO_PROJ GDAL::GDAL)

# Two binaries (src/cli/commands.hpp): stwo runs every command without loading
# GDAL; for import, export and report it execs stwo-geo, which lands beside it.
add_library(stwo_cli_geo src/cli/cmd_import.cpp src/cli/cmd_export.cpp src/cli/cmd_report.cpp src/cli/cmd_geo.cpp)
target_link_libraries(stwo_cli_geo PUBLIC stwo_cli_lib stwo_import stwo_export)
add_executable(stwo-geo src/cli/main_geo.cpp)
target_link_libraries(stwo-geo PRIVATE stwo_cli_geo)
# ---- stwo serve: the planning service (src/stwo/service, docs/SERVICE.md) ----
# cpp-httplib (Debian's libcpp-httplib-dev: the header and its compiled part,
# found with pkg-config) and SQLite.
find_package(SQLite3 REQUIRED)
pkg_check_modules(STWO_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
stwo_layer(stwo_service DIR src/stwo/service
  FILES request.cpp request.hpp store.cpp store.hpp service.cpp service.hpp replay.cpp replay.hpp http_server.cpp
        http_server.hpp
  USES stwo_report PACKAGES PkgConfig::STWO_HTTPLIB SQLite::SQLite3 Threads::Threads)
# What every front end (the CLI, the Python module) sits on: scenario
# overrides, method lists, search settings and their checks.
stwo_layer(stwo_run DIR src/stwo/run
  FILES options.cpp options.hpp world_setup.cpp world_setup.hpp plan_run.cpp plan_run.hpp USES stwo_sweep)
target_sources(stwo_cli_lib PRIVATE src/cli/cmd_serve.cpp)
target_link_libraries(stwo_cli_lib PUBLIC stwo_service)
if(STWO_BUILD_BENCH)
  # Load test: 16 clients book 200 flights (bench/bench_service.cpp).
  add_executable(stwo_bench_service bench/bench_service.cpp)
  target_link_libraries(stwo_bench_service PRIVATE stwo_service)
  target_compile_definitions(stwo_bench_service PRIVATE STWO_BINARY="$<TARGET_FILE:stwo>")
  set_target_properties(stwo_bench_service PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()
# ---- end stwo serve ----

add_executable(stwo src/cli/main.cpp)
target_link_libraries(stwo PRIVATE stwo_cli_lib)
# CLI11 (2.1, header only) costs about 40 s of -O3 compile in every file that
# includes it: the 18 command files took 700 of the cold build's 1 900 CPU
# seconds. Compiled as unity batches (two for stwo, one for stwo-geo: two
# cores), CLI11 is compiled three times instead (STWO_UNITY above).
set_target_properties(stwo_cli_lib PROPERTIES UNITY_BUILD ${STWO_UNITY} UNITY_BUILD_BATCH_SIZE 7)
set_target_properties(stwo_cli_geo PROPERTIES UNITY_BUILD ${STWO_UNITY} UNITY_BUILD_BATCH_SIZE 4)
add_dependencies(stwo stwo-geo)
# The CLI binaries land at build/stwo and build/stwo-geo whatever the generator's layout.
set_target_properties(stwo stwo-geo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# `cmake --install` and `make package` (docs/INSTALL.md): the binaries, and the library for
# find_package(stwo) and pkg-config (target stwo::stwo, which tests/install builds against).
include(cmake/install.cmake)

if(STWO_FUZZ)
  add_subdirectory(fuzz)
endif()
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

# The Python module (python/; skipped when pybind11 is not installed).
option(STWO_BUILD_PYTHON "Build the Python module" ON)
if(STWO_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Last: CPack packages what every install() rule above installs.
include(cmake/package.cmake)
