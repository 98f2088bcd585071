# The installed library (docs/INSTALL.md).

# Every public header compiles on its own: one translation unit per header under src/stwo (what
# cmake/install.cmake installs), including it twice (include guard) and nothing else, against
# stwo::stwo alone. Built with the tests, so a header that leans on its includer breaks the build.
# The plain build checks it; a sanitized build (make sanitize) would only compile them again, slower.
if(NOT STWO_SANITIZE)
  file(GLOB_RECURSE stwo_public_headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/src
       ${PROJECT_SOURCE_DIR}/src/stwo/*.hpp)
  set(stwo_header_tus)
  foreach(header IN LISTS stwo_public_headers)
    string(REGEX REPLACE "\\.hpp$" ".cpp" tu ${CMAKE_CURRENT_BINARY_DIR}/headers/${header})
    # file(CONFIGURE) rewrites only on change, so a reconfigure does not rebuild them all.
    file(CONFIGURE OUTPUT ${tu} CONTENT "#include \"${header}\"\n#include \"${header}\"\n" @ONLY)
    list(APPEND stwo_header_tus ${tu})
  endforeach()
  add_library(stwo_header_check OBJECT ${stwo_header_tus})
  target_link_libraries(stwo_header_check PRIVATE stwo::stwo)
endif()

# cmake --install into a temporary prefix, examples/consumer built against it through
# find_package(stwo) and through pkg-config, its plan compared with the installed `stwo plan`.
# It installs what the build made, so it needs every installed target built (the default build).
# Not in a sanitized build (`make sanitize`): its archives need the sanitizer runtimes, which a
# consumer built with plain flags does not link; nobody installs such a build.
if(NOT STWO_SANITIZE)
  add_test(NAME Install.Consumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Install.Consumer PROPERTIES LABELS install TIMEOUT 300)
endif()
