# `make package` (docs/INSTALL.md): a Debian package of what cmake/install.cmake installs, under
# /usr, as build/stwo_<version>_amd64.deb. Tests, benchmarks and the Python module have no
# install rules, so they stay out of it.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME stwo)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "backhaul-aware multi-UAV path planning (STWO)")
set(CPACK_PACKAGE_DESCRIPTION
    "The STWO planner and its three baselines: the stwo and stwo-geo command-line tools, and the C++20 \
library with its headers, CMake package (find_package(stwo)) and pkg-config file.")
set(STWO_PACKAGE_CONTACT "stwo maintainers <stwo@localhost>" CACHE STRING "Maintainer field of the Debian package")
set(CPACK_PACKAGE_CONTACT "${STWO_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # stwo_<version>_<arch>.deb, Debian's own naming
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DIRECTORY ${CMAKE_BINARY_DIR})

# Depends: from the binaries' shared libraries through dpkg-shlibdeps (dpkg-dev), which gets the
# package names and minimum versions right; without it, the packages Debian 12 ships the libraries
# the binaries link directly in (what dpkg-shlibdeps lists, without versions).
find_program(STWO_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(STWO_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
else()
  message(STATUS "dpkg-shlibdeps not found (dpkg-dev): `make package` lists Debian 12's package names")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "libc6, libstdc++6, libgcc-s1, libgdal32, libproj25, libsqlite3-0, libcpp-httplib0.11")
endif()
# Building against the library (headers and static archives) needs the -dev packages of what it
# uses; the command-line tools do not, hence Suggests rather than Depends.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS
    "nlohmann-json3-dev, libgdal-dev, libproj-dev, libsqlite3-dev, libcpp-httplib-dev, pkg-config, python3-matplotlib")

include(CPack)
