cmake_minimum_required(VERSION 3.25)
project(rotkit VERSION 0.1.0 DESCRIPTION "3-D rotations with every convention explicit" LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# ---------------------------------------------------------------------------------------------
# The library: the scalar core is header-only, C++17, on Eigen 3.4; the batch engine
# (rotkit/batch.hpp, src/batch/) is compiled and linked through the same target.
add_library(rotkit INTERFACE)
add_library(rotkit::rotkit ALIAS rotkit)
target_include_directories(rotkit INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(rotkit INTERFACE cxx_std_17)
target_link_libraries(rotkit INTERFACE Eigen3::Eigen)
# The kernels' error analyses, and the same bits as the batch engine, hold for the expressions
# as written: no contraction of a·b + c into an FMA in the users' translation units either
# (g++ contracts by default wherever the target has FMA, i.e. always on aarch64 and with
# -march=native on x86-64; clang within expressions). Exact products are explicit (two_prod).
target_compile_options(rotkit INTERFACE $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>:-ffp-contract=off>)

install(TARGETS rotkit EXPORT rotkitTargets)
install(DIRECTORY include/rotkit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT rotkitTargets NAMESPACE rotkit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotkit)
configure_package_config_file(cmake/rotkitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/rotkitConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotkit)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rotkitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rotkitConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/rotkitConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotkit)

# ---------------------------------------------------------------------------------------------
# Everything else is built only when rotkit is the top-level project (not via add_subdirectory).
option(ROTKIT_BUILD_TOOLS "Build the rotkit command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(ROTKIT_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(ROTKIT_BUILD_EXAMPLES "Build the lecture examples" ${PROJECT_IS_TOP_LEVEL})
option(ROTKIT_BUILD_BENCH "Build the benchmarks and the accuracy report" ${PROJECT_IS_TOP_LEVEL})
option(ROTKIT_BUILD_PYTHON "Build the Python module when Python 3 dev files and pybind11 are found" ${PROJECT_IS_TOP_LEVEL})
option(ROTKIT_SANITIZE "Build our targets with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Warnings are errors in our own code (never exported to users).
add_library(rotkit_dev_flags INTERFACE)
target_compile_options(rotkit_dev_flags INTERFACE -Wall -Wextra -Wpedantic -Werror)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "aarch64|arm64")
  # g++'s notes that GCC 10.1 changed how aarch64 passes some structs: about ABI compatibility
  # with objects built by GCC < 10, which a build from source does not mix in.
  target_compile_options(rotkit_dev_flags INTERFACE -Wno-psabi)
endif()
# The kernels' error analyses are of the expressions as written: no contraction of a·b + c into
# an FMA behind their back (g++ and clang contract by default wherever FMA exists), so the
# batch engine's tiers and the scalar API round identically and the tests see what users of a
# portable build get. (kernels/lane.hpp: exact products are explicit, via two_prod.)
target_compile_options(rotkit_dev_flags INTERFACE -ffp-contract=off)
if(ROTKIT_SANITIZE)
  target_compile_options(rotkit_dev_flags INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(rotkit_dev_flags INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(src/batch)
add_subdirectory(src/identify)
include(cmake/binary128.cmake)  # the tests' and the accuracy report's binary128 references
target_link_libraries(rotkit INTERFACE rotkit_batch)

if(ROTKIT_BUILD_TESTS)
  enable_testing()
endif()
foreach(dir tools tests examples bench)
  string(TOUPPER ${dir} DIR)
  if(DIR STREQUAL "BENCH")
    set(opt ROTKIT_BUILD_BENCH)
  else()
    set(opt ROTKIT_BUILD_${DIR})
  endif()
  if(${opt} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
if(ROTKIT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
