# rotkit_accuracy: the accuracy report (docs/accuracy.md). Its oracle needs a binary128 type
# (tests/binary128.hpp: long double on aarch64, __float128 with libquadmath on x86-64); peers
# are used when found, so the build works with any subset of them installed.
if(NOT ROTKIT_HAVE_BINARY128)  # cmake/binary128.cmake
  message(STATUS "rotkit_accuracy: no binary128 type on this target (neither a binary128 long double nor __float128 with libquadmath); the accuracy report is not built")
  return()
endif()

add_executable(rotkit_accuracy main.cpp families.cpp reference.cpp rotkit_lib.cpp rotkit_batch_lib.cpp peers_cpp.cpp)
find_package(Threads REQUIRED)
target_link_libraries(rotkit_accuracy PRIVATE rotkit::rotkit rotkit_dev_flags rotkit_binary128 Threads::Threads)
# g++ 12 -O2 reports a false "may be used uninitialized" inside Eigen's JacobiSVD (used by
# RotationMatrix::nearest) for the singular values it has just computed; silenced for this
# one translation unit only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(rotkit_lib.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
target_compile_definitions(rotkit_accuracy PRIVATE
  ROTKIT_ACCURACY_PY="${CMAKE_CURRENT_SOURCE_DIR}/peers_py.py")

# Peers: each one only if found (bench/CMakeLists.txt).
rotkit_link_peers(rotkit_accuracy ROTKIT_ACC)

# The test suite runs the same checks on fewer samples (2000 per family): exit 1 = a miss.
add_test(NAME accuracy_quick COMMAND rotkit_accuracy --quick)
