# libFuzzer harnesses (clang only): configure with -DSTWO_FUZZ=ON and clang++;
# `make fuzz` does it in build-fuzz and runs each for FUZZ_SECONDS.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "STWO_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
endif()
add_custom_target(stwo_fuzzers)
foreach(harness scenario result jobfile)
  add_executable(fuzz_${harness} fuzz_${harness}.cpp)
  target_link_libraries(fuzz_${harness} PRIVATE stwo::stwo)
  target_compile_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  add_dependencies(stwo_fuzzers fuzz_${harness})
endforeach()
# (d) the planning service's booking bodies (stwo serve).
add_executable(fuzz_request fuzz_request.cpp)
target_link_libraries(fuzz_request PRIVATE stwo_service)
target_compile_options(fuzz_request PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_request PRIVATE -fsanitize=fuzzer)
add_dependencies(stwo_fuzzers fuzz_request)
