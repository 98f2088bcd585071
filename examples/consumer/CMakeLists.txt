# A program built against an installed stwo (docs/INSTALL.md):
#   cmake -S examples/consumer -B consumer-build -DCMAKE_PREFIX_PATH=<prefix> && cmake --build consumer-build
cmake_minimum_required(VERSION 3.25)
project(stwo_consumer LANGUAGES CXX)

find_package(stwo 0.1 REQUIRED)

add_executable(stwo_consumer main.cpp)
# stwo::stwo carries the include directory, C++20 and every library it needs.
target_link_libraries(stwo_consumer PRIVATE stwo::stwo)
