find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(stwo_tests
  test_radio.cpp
  test_optical.cpp
  test_world.cpp
  test_optimality.cpp
  test_heuristic.cpp
  test_evaluate.cpp
  test_io.cpp
  test_validation.cpp
  test_sweep.cpp
  test_files.cpp
  test_geometry.cpp
  test_import.cpp
  test_scale.cpp
  test_suboptimality.cpp)
target_link_libraries(stwo_tests PRIVATE stwo_core GTest::gtest GTest::gtest_main)
target_link_libraries(stwo_tests PRIVATE stwo_import)
gtest_discover_tests(stwo_tests DISCOVERY_TIMEOUT 60)

# Command-line tests run the real binary.
add_executable(stwo_cli_tests test_cli.cpp)
target_link_libraries(stwo_cli_tests PRIVATE stwo_core GTest::gtest GTest::gtest_main)
target_compile_definitions(stwo_cli_tests PRIVATE STWO_BINARY="$<TARGET_FILE:stwo>"
                                                   STWO_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
add_dependencies(stwo_cli_tests stwo)
gtest_discover_tests(stwo_cli_tests DISCOVERY_TIMEOUT 60)

# Hardening regressions through the real binary (no shell between test and stwo).
add_executable(stwo_cli_hardening_tests test_cli_hardening.cpp)
target_link_libraries(stwo_cli_hardening_tests PRIVATE stwo_core GTest::gtest GTest::gtest_main)
target_compile_definitions(stwo_cli_hardening_tests PRIVATE STWO_BINARY="$<TARGET_FILE:stwo>")
add_dependencies(stwo_cli_hardening_tests stwo)
gtest_discover_tests(stwo_cli_hardening_tests DISCOVERY_TIMEOUT 60)

# --shard auto (Slurm job arrays): the environment mapping, and through the binary.
target_sources(stwo_tests PRIVATE test_shard_env.cpp)
target_sources(stwo_cli_tests PRIVATE test_cli_shard.cpp)

# Validated input through the real binary.
add_executable(stwo_cli_input_tests test_cli_input.cpp)
target_link_libraries(stwo_cli_input_tests PRIVATE stwo_core GTest::gtest GTest::gtest_main)
target_compile_definitions(stwo_cli_input_tests PRIVATE STWO_BINARY="$<TARGET_FILE:stwo>")
add_dependencies(stwo_cli_input_tests stwo)
gtest_discover_tests(stwo_cli_input_tests DISCOVERY_TIMEOUT 60)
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

add_executable(stwo_export_tests test_exports.cpp)
target_link_libraries(stwo_export_tests PRIVATE stwo_export GTest::gtest GTest::gtest_main)
gtest_discover_tests(stwo_export_tests DISCOVERY_TIMEOUT 60)

# `stwo import` on the fixtures in tests/data/import, with cs2cs (proj-bin) as the reference.
add_executable(stwo_import_tests test_import_cli.cpp)
target_link_libraries(stwo_import_tests PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(stwo_import_tests PRIVATE STWO_BINARY="$<TARGET_FILE:stwo>"
                                                      STWO_IMPORT_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data/import"
                                                      STWO_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
add_dependencies(stwo_import_tests stwo)
gtest_discover_tests(stwo_import_tests DISCOVERY_TIMEOUT 60)

# Beyond the paper: the PeakLoad bound, order strategies, costs, NC.
target_sources(stwo_tests PRIVATE test_bound.cpp test_order.cpp test_negotiated.cpp test_beyond_costs.cpp)
target_sources(stwo_cli_tests PRIVATE test_cli_beyond.cpp)
# Coarse cost-to-go bounds and the region DP.
target_sources(stwo_tests PRIVATE test_coarse.cpp)

# Grazing contacts with polygon buildings, and their reproducers in tests/data/graze.
target_sources(stwo_tests PRIVATE test_geometry_graze.cpp)
set_source_files_properties(test_geometry_graze.cpp PROPERTIES
                            COMPILE_DEFINITIONS "STWO_GRAZE_DATA=\"${CMAKE_CURRENT_SOURCE_DIR}/data/graze\"")

# A new user's first hour: typo help, --out checks, reproduce --quick, check on the wrong file.
target_sources(stwo_cli_hardening_tests PRIVATE test_cli_usability.cpp)

# stwo serve (the planning service): tests/service.
add_subdirectory(service)

# The installed library: public headers alone, cmake --install and a consumer (tests/install).
add_subdirectory(install)
