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
  test_sweep.cpp
  test_scale.cpp
  test_suboptimality.cpp)
target_link_libraries(stwo_tests PRIVATE stwo_core GTest::gtest GTest::gtest_main)
gtest_discover_tests(stwo_tests DISCOVERY_TIMEOUT 60)

# Command-line tests run the real binary.
add_executable(stwo_cli_tests test_cli.cpp)
target_link_libraries(stwo_cli_tests PRIVATE stwo_core GTest::gtest GTest::gtest_main)
target_compile_definitions(stwo_cli_tests PRIVATE STWO_BINARY="$<TARGET_FILE:stwo>"
                                                   STWO_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
add_dependencies(stwo_cli_tests stwo)
gtest_discover_tests(stwo_cli_tests DISCOVERY_TIMEOUT 60)
