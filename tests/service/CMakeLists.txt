# `stwo serve` (src/stwo/service): its parts in process, and the real binary
# through HTTP (each test starts its own server on a free port).
add_executable(stwo_service_tests test_service_units.cpp test_service_api.cpp)
target_link_libraries(stwo_service_tests PRIVATE stwo_service GTest::gtest GTest::gtest_main)
target_compile_definitions(stwo_service_tests PRIVATE STWO_BINARY="$<TARGET_FILE:stwo>")
add_dependencies(stwo_service_tests stwo)
gtest_discover_tests(stwo_service_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The crash loop: >= 50 SIGKILLs during a stream of bookings (STWO_CRASH_ROUNDS).
add_executable(stwo_service_crash_tests test_service_crash.cpp)
target_link_libraries(stwo_service_crash_tests PRIVATE stwo_service GTest::gtest GTest::gtest_main)
target_compile_definitions(stwo_service_crash_tests PRIVATE STWO_BINARY="$<TARGET_FILE:stwo>")
add_dependencies(stwo_service_crash_tests stwo)
gtest_discover_tests(stwo_service_crash_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS service-crash TIMEOUT 900)
