# Google Benchmark suite: build/bench/stwo_bench (run it with `make bench`).
add_executable(stwo_bench bench_planners.cpp)
target_link_libraries(stwo_bench PRIVATE stwo::stwo benchmark::benchmark_main)
set_target_properties(stwo_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
