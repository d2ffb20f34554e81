# The batch engine (rotkit/batch.hpp): compiled code, linked into the rotkit::rotkit target.
# One translation unit per instruction set, each with its own -m flags; batch.cpp picks the
# best one the machine has at run time, so the library itself is built portably.
find_package(Threads REQUIRED)
find_path(ROTKIT_XSIMD_INCLUDE xsimd/xsimd.hpp REQUIRED)
find_path(ROTKIT_SLEEF_INCLUDE sleef.h REQUIRED)
find_library(ROTKIT_SLEEF_LIBRARY sleef REQUIRED)

# Every tier's source is compiled on every architecture; a tier whose instruction set the
# target lacks compiles to a function returning null (tier_*.cpp), so batch.cpp needs no #if.
add_library(rotkit_batch STATIC
  batch.cpp element.cpp tier_scalar.cpp tier_sse2.cpp tier_avx2.cpp tier_avx512.cpp tier_neon.cpp)
set_target_properties(rotkit_batch PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME batch)
target_include_directories(rotkit_batch
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_include_directories(rotkit_batch SYSTEM PRIVATE ${ROTKIT_XSIMD_INCLUDE} ${ROTKIT_SLEEF_INCLUDE})
target_compile_features(rotkit_batch PUBLIC cxx_std_17)
target_link_libraries(rotkit_batch PUBLIC Eigen3::Eigen PRIVATE Threads::Threads ${ROTKIT_SLEEF_LIBRARY}
                      $<BUILD_INTERFACE:rotkit_dev_flags>)
# (rotkit_dev_flags also gives -ffp-contract=off: every tier evaluates the kernels as written.)
# NEON (AdvSIMD) is part of the aarch64 baseline: tier_neon.cpp needs no flag there.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(tier_sse2.cpp PROPERTIES COMPILE_OPTIONS "-msse2")
  set_source_files_properties(tier_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(tier_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mfma")
endif()
install(TARGETS rotkit_batch EXPORT rotkitTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
