# rotkit_accuracy: the accuracy report of issue 4 (docs/accuracy.md). It needs g++'s
# __float128 and libquadmath for its reference; peers are used when found, so the build works
# with any subset of them installed.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LIBRARIES quadmath)
check_cxx_source_compiles([=[
#include <quadmath.h>
int main() { __extension__ __float128 x = 2; return sqrtq(x) > 1 ? 0 : 1; }
]=] ROTKIT_HAVE_QUADMATH)
unset(CMAKE_REQUIRED_LIBRARIES)
if(NOT ROTKIT_HAVE_QUADMATH)
  message(STATUS "rotkit_accuracy: no __float128/libquadmath with this compiler; the accuracy report is not built")
  return()
endif()

add_executable(rotkit_accuracy main.cpp reference.cpp rotkit_lib.cpp rotkit_batch_lib.cpp peers_cpp.cpp)
find_package(Threads REQUIRED)
target_link_libraries(rotkit_accuracy PRIVATE rotkit::rotkit rotkit_dev_flags quadmath Threads::Threads)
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
