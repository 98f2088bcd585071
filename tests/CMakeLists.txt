find_package(GTest REQUIRED)
include(GoogleTest)

# stwo_add_test(NAME SOURCES f.cpp ... LIBS lib ... [BINARY] [PROPERTIES ...]): one GoogleTest
# executable, its tests discovered into ctest. Its sources include the toolkit (testing.hpp,
# support.hpp, cli_fixture.hpp) by name; BINARY gives them the real `stwo` as STWO_BINARY (and
# builds it first) and the report scripts as STWO_TOOLS_DIR. Tests mirror src/stwo: one folder and
# one executable per layer (linking the layers below it too: fixtures are written and read with io).
function(stwo_add_test name)
  cmake_parse_arguments(T "BINARY" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  # GoogleTest and nlohmann-json are parsed and their templates compiled once per batch of four
  # test files instead of once per file (the CLI tests: 198 s of compile as eight files, 105 s as
  # two batches).
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${STWO_UNITY} UNITY_BUILD_BATCH_SIZE 4)
  if(T_BINARY)
    target_compile_definitions(${name} PRIVATE STWO_BINARY="$<TARGET_FILE:stwo>"
                                               STWO_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
    add_dependencies(${name} stwo)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${T_PROPERTIES})
endfunction()

stwo_add_test(stwo_model_tests LIBS stwo_run stwo_eval
  SOURCES model/test_radio.cpp model/test_optical.cpp model/test_world.cpp model/test_geometry.cpp
          model/test_geometry_graze.cpp model/test_validation.cpp)
# Grazing contacts with polygon buildings: their reproducers in tests/data/graze.
target_compile_definitions(stwo_model_tests PRIVATE STWO_GRAZE_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data/graze")
# The planners against the brute-force oracle (support.hpp), the bounds, orders, NC, costs beyond the paper.
stwo_add_test(stwo_search_tests LIBS stwo_run stwo_eval
  SOURCES search/test_optimality.cpp search/test_heuristic.cpp search/test_scale.cpp search/test_suboptimality.cpp
          search/test_bound.cpp search/test_order.cpp search/test_negotiated.cpp search/test_beyond_costs.cpp
          search/test_coarse.cpp search/test_region_dp.cpp)
stwo_add_test(stwo_eval_tests LIBS stwo_run stwo_eval SOURCES eval/test_evaluate.cpp)
stwo_add_test(stwo_io_tests LIBS stwo_run stwo_eval stwo_import SOURCES io/test_io.cpp io/test_files.cpp io/test_import.cpp)
stwo_add_test(stwo_export_tests LIBS stwo_export SOURCES io/test_exports.cpp)
stwo_add_test(stwo_sweep_tests LIBS stwo_run stwo_eval SOURCES sweep/test_sweep.cpp sweep/test_shard_env.cpp)
# The real binary: commands, hardening, input checks, the first hour, `stwo import` on the fixtures
# in tests/data/import (cs2cs, from proj-bin, as the reference).
stwo_add_test(stwo_cli_tests BINARY LIBS stwo_run
  SOURCES cli/test_cli.cpp cli/test_cli_sweep.cpp cli/test_cli_beyond.cpp cli/test_cli_shard.cpp cli/test_cli_hardening.cpp
          cli/test_cli_usability.cpp cli/test_cli_input.cpp cli/test_import_cli.cpp)
target_compile_definitions(stwo_cli_tests PRIVATE STWO_IMPORT_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data/import")

# Exports and the report, checked with outside tools: GDAL's ogrinfo, PROJ's
# cs2cs, XML and CSV parsers, and Debian's headless Chromium (tests/browser).
# The house style (.clang-format) holds for every tracked C++ file.
add_test(NAME Format.TreeFollowsClangFormat COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_check.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(Format.TreeFollowsClangFormat PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME Exports.OutsideTools
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/exports/test_exports.py $<TARGET_FILE:stwo>
                 ${CMAKE_CURRENT_BINARY_DIR}/exports-work)
add_test(NAME Report.Browser
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser/test_report.py $<TARGET_FILE:stwo>
                 ${CMAKE_CURRENT_BINARY_DIR}/browser-work)
# About 30 s on a quiet machine, 4 min when the two cores are shared with builds.
set_tests_properties(Report.Browser PROPERTIES TIMEOUT 480)

# ns-3 replays the exported ns-2 trace (built only when Debian's ns-3 is found).
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(STWO_NS3 QUIET ns3-core ns3-network ns3-mobility)
endif()
if(STWO_NS3_FOUND)
  add_executable(stwo_ns3_check ns3/ns2_trace_check.cpp)
  # Only the libraries: ns-3's .pc Cflags hold a malformed "-I/usr;"; its headers are in /usr/include.
  target_link_libraries(stwo_ns3_check PRIVATE ${STWO_NS3_LINK_LIBRARIES} nlohmann_json::nlohmann_json)
  add_test(NAME Ns3.TraceMatchesPaths
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ns3/run_ns3_check.sh $<TARGET_FILE:stwo>
                   $<TARGET_FILE:stwo_ns3_check> ${CMAKE_CURRENT_BINARY_DIR}/ns3-work)
else()
  message(STATUS "ns-3 (libns3-dev) not found: the ns-3 trace check is not built")
endif()

# stwo serve (the planning service): tests/service.
add_subdirectory(service)

# The installed library: public headers alone, cmake --install and a consumer (tests/install).
add_subdirectory(install)

# The library layers: includes point down (the link half is cmake/layers.cmake's NAME_alone targets).
add_test(NAME Layers.IncludesPointDown
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py ${PROJECT_BINARY_DIR}/layers.txt
                 ${PROJECT_SOURCE_DIR})
