# The Python module: rotkit._rotkit (pybind11, python/src/module.cpp and the bind_*.cpp files) and the pure
# Python package python/rotkit/. Built whenever Python 3's development files and pybind11 are
# installed (Debian: python3-dev, pybind11-dev / python3-pybind11); skipped with a message
# otherwise. The package is assembled in <build>/python/rotkit, so
#   PYTHONPATH=<build>/python /usr/bin/python3 -c "import rotkit"
# works from the build tree; `pip install --no-build-isolation .` builds the same target
# through setup.py.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's interpreter (it has numpy, scipy, pytest, dask), not whichever python3 is first on PATH.
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
# NumPy: rotation_base.cpp makes its results with numpy's C API (the headers come with
# python3-numpy).
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "rotkit: the Python module is not built (needs python3-dev, python3-numpy and pybind11-dev)")
  return()
endif()
# Under the sanitizers (the asan preset, clang) the module and the batch engine it links are
# instrumented, and the interpreter is not: the module links the shared sanitizer runtime
# (-shared-libsan), which the python test preloads into /usr/bin/python3. GCC's sanitized builds
# skip the module.
if(ROTKIT_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(STATUS "rotkit: the Python module is not built in a sanitizer build with ${CMAKE_CXX_COMPILER_ID} (clang only)")
    return()
  endif()
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so
                  OUTPUT_VARIABLE ROTKIT_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT EXISTS "${ROTKIT_ASAN_RUNTIME}")
    message(STATUS "rotkit: the Python module is not built in this sanitizer build (no shared ASan runtime found)")
    return()
  endif()
endif()
message(STATUS "rotkit: the Python module is built for ${Python3_EXECUTABLE} (${Python3_VERSION})")

set(ROTKIT_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/rotkit)
# NO_EXTRAS: no link-time optimization (its serial LTRANS link costs CI a minute; the work is in
# the batch engine, which is compiled and optimized on its own).
pybind11_add_module(_rotkit MODULE NO_EXTRAS src/module.cpp src/marshal.cpp src/bind_conversions.cpp src/bind_angles.cpp
                    src/bind_lie.cpp src/bind_estimation.cpp src/bind_identify.cpp src/rotation_base.cpp src/rules.cpp)
target_link_libraries(_rotkit PRIVATE rotkit::rotkit rotkit_dev_flags)
target_include_directories(_rotkit SYSTEM PRIVATE ${Python3_NumPy_INCLUDE_DIRS})
if(ROTKIT_SANITIZE)
  target_link_options(_rotkit PRIVATE -shared-libsan)
endif()
set_target_properties(_rotkit PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ROTKIT_PYTHON_PACKAGE_DIR})
# pybind11 headers are not ours: no -Werror on their warnings.
get_target_property(ROTKIT_PYBIND11_INCLUDES pybind11::headers INTERFACE_INCLUDE_DIRECTORIES)
if(ROTKIT_PYBIND11_INCLUDES)
  target_include_directories(_rotkit SYSTEM PRIVATE ${ROTKIT_PYBIND11_INCLUDES})
endif()

# The pure-Python files next to the compiled module (copied whenever _rotkit is built).
file(GLOB ROTKIT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rotkit/*.py)
add_custom_target(rotkit_python_files
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ROTKIT_PYTHON_PACKAGE_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${ROTKIT_PYTHON_SOURCES} ${ROTKIT_PYTHON_PACKAGE_DIR}
  COMMENT "rotkit: the Python package in ${ROTKIT_PYTHON_PACKAGE_DIR}")
add_dependencies(_rotkit rotkit_python_files)

if(ROTKIT_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/python)
  # The pytest suite (against scipy 1.10 on the same inputs) and the Dask test, with the
  # module from this build tree. -p no:cacheprovider: nothing written into the source tree.
  if(ROTKIT_SANITIZE)
    # The suite without the Dask test (its worker processes add minutes under ASan and test no C
    # code of ours beyond the rest); leaks are not checked (the interpreter's own allocations
    # outlive it by design); --capture=sys, so a sanitizer's report (written to fd 2) is shown.
    add_test(NAME python
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider --capture=sys
                     --ignore=${PROJECT_SOURCE_DIR}/tests/python/test_dask.py ${PROJECT_SOURCE_DIR}/tests/python)
    set_tests_properties(python PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;LD_PRELOAD=${ROTKIT_ASAN_RUNTIME};ASAN_OPTIONS=detect_leaks=0:abort_on_error=1"
      TIMEOUT 300)
  else()
    add_test(NAME python
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
    set_tests_properties(python PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1" TIMEOUT 300)
  endif()
endif()
