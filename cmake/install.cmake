# Install rules (docs/INSTALL.md), included from the top-level CMakeLists.txt after every target
# is defined. `cmake --install build --prefix P` gives:
#   P/bin/stwo, P/bin/stwo-geo      the two binaries (stwo execs stwo-geo beside it)
#   P/share/stwo/tools              report.py for an installed `stwo reproduce` (README: STWO_TOOLS_DIR)
#   P/include/stwo/...              the public headers, src/stwo's tree as it is
#   P/lib/libstwo_*.a               the library, as the static archives the build makes
#   P/lib/cmake/stwo/               stwoConfig.cmake: find_package(stwo), target stwo::stwo
#   P/lib/pkgconfig/stwo.pc         pkg-config --cflags --libs stwo
# The CLI's own libraries (src/cli) are not API and are not installed.
include(CMakePackageConfigHelpers)

install(TARGETS stwo stwo-geo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY tools/ DESTINATION ${CMAKE_INSTALL_DATADIR}/stwo/tools FILES_MATCHING PATTERN "*.py")

# Every library whose headers are under src/stwo. Listed here once: the umbrella links them, the
# export set holds them, stwo.pc names them (in link order: users before what they use).
set(STWO_PUBLIC_LIBRARIES stwo_run stwo_service stwo_export stwo_import stwo_report stwo_sweep stwo_eval stwo_io
                          stwo_search stwo_model)

# stwo::stwo, the one target a consumer links: an interface library over the layers (a consumer may
# also link one layer, stwo::stwo_search say, and what it uses). (The name `stwo` is
# taken by the binary, hence stwo_lib with EXPORT_NAME stwo.)
add_library(stwo_lib INTERFACE)
target_link_libraries(stwo_lib INTERFACE ${STWO_PUBLIC_LIBRARIES})
set_target_properties(stwo_lib PROPERTIES EXPORT_NAME stwo)
add_library(stwo::stwo ALIAS stwo_lib)

install(TARGETS ${STWO_PUBLIC_LIBRARIES} stwo_lib EXPORT stwoTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})  # include/ comes with stwo_model's INSTALL_INTERFACE
# Only headers: the report's assets and the sources stay behind. The generated
# stwo/report/report_assets.hpp is included by report.cpp alone, so it is not installed.
install(DIRECTORY src/stwo DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp"
        PATTERN assets EXCLUDE)  # else an empty include/stwo/report/assets/

set(STWO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/stwo)
install(EXPORT stwoTargets NAMESPACE stwo:: FILE stwoTargets.cmake DESTINATION ${STWO_CMAKE_DIR})
configure_package_config_file(cmake/stwoConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/stwoConfig.cmake
                              INSTALL_DESTINATION ${STWO_CMAKE_DIR})
# 0.x: a minor release may change the API, so only the same major.minor satisfies a request.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/stwoConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/stwoConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/stwoConfigVersion.cmake
        DESTINATION ${STWO_CMAKE_DIR})

# stwo.pc finds its prefix from its own place (${pcfiledir}), so the file is right under any
# --prefix given at install time, not only the CMAKE_INSTALL_PREFIX configured here.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(STWO_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH STWO_PC_UP "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
  string(REGEX REPLACE "/$" "" STWO_PC_UP "${STWO_PC_UP}")
  set(STWO_PC_PREFIX "\${pcfiledir}/${STWO_PC_UP}")
endif()
list(TRANSFORM STWO_PUBLIC_LIBRARIES PREPEND "-l" OUTPUT_VARIABLE STWO_PC_LIBS)
list(JOIN STWO_PC_LIBS " " STWO_PC_LIBS)
configure_file(cmake/stwo.pc.in ${CMAKE_CURRENT_BINARY_DIR}/stwo.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/stwo.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
