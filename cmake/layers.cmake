# The library layers (docs/ARCHITECTURE.md), each declared once with its
# sources (headers included: every file under src/stwo belongs to exactly one
# layer) and the layers it uses:
#
#   stwo_layer(NAME DIR src/stwo/x FILES a.cpp a.hpp ... USES stwo_y ... [PACKAGES t ...] [PRIVATE_PACKAGES t ...])
#
# Two checks hold every layer to what it declares:
# - NAME_alone, a shared object made of the whole archive and linked with
#   -Wl,--no-undefined against its USES and PACKAGES alone: it fails to link
#   when the layer calls into a library it does not declare (plain builds;
#   `cmake --build build --target stwo_layers` builds just these);
# - Layers.IncludesPointDown (tests/layers/check_layers.py) reads
#   build/layers.txt, written here, and fails when a file includes a header
#   of a layer that its own layer does not use, directly or through others.
set(STWO_LAYERS_FILE ${CMAKE_BINARY_DIR}/layers.txt)
file(WRITE ${STWO_LAYERS_FILE} "# layer | uses | files (written by cmake/layers.cmake)\n")
add_custom_target(stwo_layers)

function(stwo_layer name)
  cmake_parse_arguments(L "" "DIR" "FILES;USES;PACKAGES;PRIVATE_PACKAGES" ${ARGN})
  list(TRANSFORM L_FILES PREPEND "${L_DIR}/")
  add_library(${name} STATIC ${L_FILES})
  target_link_libraries(${name} PUBLIC ${L_USES} ${L_PACKAGES} PRIVATE ${L_PRIVATE_PACKAGES})
  list(JOIN L_USES ";" uses)
  list(JOIN L_FILES ";" files)
  file(APPEND ${STWO_LAYERS_FILE} "${name}|${uses}|${files}\n")
  # A shared object needs every symbol resolved; ASan's and libFuzzer's
  # runtimes are linked into executables only, so the check is for plain builds.
  if(NOT STWO_SANITIZE AND NOT STWO_FUZZ)
    add_library(${name}_alone SHARED ${PROJECT_SOURCE_DIR}/cmake/layer_alone.cpp)
    target_link_libraries(${name}_alone PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${name}>")
    target_link_options(${name}_alone PRIVATE -Wl,--no-undefined)
    add_dependencies(stwo_layers ${name}_alone)
  endif()
endfunction()
