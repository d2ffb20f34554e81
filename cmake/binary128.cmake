# rotkit_binary128: what tests/binary128.hpp needs on this target. Where long double is
# binary128 (aarch64 Linux) nothing; elsewhere g++'s __float128 and libquadmath. Sets
# ROTKIT_HAVE_BINARY128 (false on a target with neither: the accuracy report is not built).
include(CheckCXXSourceCompiles)
check_cxx_source_compiles([=[
#include <cfloat>
static_assert(LDBL_MANT_DIG == 113, "long double is not binary128");
int main() { return 0; }
]=] ROTKIT_LONG_DOUBLE_IS_BINARY128)
set(ROTKIT_HAVE_BINARY128 ${ROTKIT_LONG_DOUBLE_IS_BINARY128})
if(NOT ROTKIT_HAVE_BINARY128)
  set(CMAKE_REQUIRED_LIBRARIES quadmath)
  check_cxx_source_compiles([=[
__extension__ typedef __float128 q;
extern "C" __extension__ q sqrtq(q);
int main() { q x = 2; return sqrtq(x) > 1 ? 0 : 1; }
]=] ROTKIT_HAVE_QUADMATH)
  unset(CMAKE_REQUIRED_LIBRARIES)
  set(ROTKIT_HAVE_BINARY128 ${ROTKIT_HAVE_QUADMATH})
endif()
add_library(rotkit_binary128 INTERFACE)
target_include_directories(rotkit_binary128 INTERFACE ${PROJECT_SOURCE_DIR}/tests)
if(ROTKIT_HAVE_BINARY128 AND NOT ROTKIT_LONG_DOUBLE_IS_BINARY128)
  target_link_libraries(rotkit_binary128 INTERFACE quadmath)
endif()
