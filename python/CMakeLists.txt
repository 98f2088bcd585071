# The `stwo` Python module (docs/PYTHON.md): stwo/_core (pybind11, over stwo_run,
# the library layer the CLI sits on too) and stwo/__init__.py, assembled in build/python/
# so that PYTHONPATH=build/python makes `import stwo` work. Built only when
# pybind11 and the Python headers are found. Debian's /usr/bin/python3 is
# preferred: a pyenv or venv python3 first on PATH would give a module for
# another interpreter (override with -DPython3_EXECUTABLE=...).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "pybind11 or the Python 3 headers not found: the Python module is skipped")
  return()
endif()
message(STATUS "Python module for ${Python3_EXECUTABLE} (pybind11 ${pybind11_VERSION})")

# The libraries it links are PIC (CMAKE_POSITION_INDEPENDENT_CODE, top level).
set(STWO_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
pybind11_add_module(stwo_python MODULE NO_EXTRAS bindings/module.cpp)
target_link_libraries(stwo_python PRIVATE stwo_run)
set_target_properties(stwo_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${STWO_PYTHON_DIR}/stwo)
configure_file(stwo/__init__.py ${STWO_PYTHON_DIR}/stwo/__init__.py COPYONLY)

if(STWO_BUILD_TESTS)
  # pytest with the same interpreter; the CLI binary for byte-for-byte comparisons.
  add_test(NAME python_api
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_api PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${STWO_PYTHON_DIR};STWO_BINARY=$<TARGET_FILE:stwo>;PYTHONDONTWRITEBYTECODE=1"
                       TIMEOUT 300)
endif()
