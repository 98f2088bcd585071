# `stwo serve` (src/stwo/service): its parts in process, and the real binary
# through HTTP (each test starts its own server on a free port).
stwo_add_test(stwo_service_tests BINARY LIBS stwo_service SOURCES test_service_units.cpp test_service_api.cpp
              PROPERTIES TIMEOUT 300)
# The crash loop: >= 50 SIGKILLs during a stream of bookings (STWO_CRASH_ROUNDS).
stwo_add_test(stwo_service_crash_tests BINARY LIBS stwo_service SOURCES test_service_crash.cpp
              PROPERTIES LABELS service-crash TIMEOUT 900)
