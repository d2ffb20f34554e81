# rotkit_speed: the speed benchmark (Google Benchmark; bench/README.md). Every peer is optional:
# a peer not found at configure time is simply not a column of the table. Run it through
# scripts/bench.sh (bench/README.md).
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "rotkit_speed: Google Benchmark not found (Debian: libbenchmark-dev); the speed benchmark is not built")
  return()
endif()

add_executable(rotkit_speed main.cpp workload.cpp rotkit_cases.cpp peer_cases.cpp)
target_link_libraries(rotkit_speed PRIVATE rotkit::rotkit rotkit_dev_flags benchmark::benchmark)
# g++ 12 with -march=native on AVX-512 reports a false "may be used uninitialized" inside
# Eigen's AVX-512 reduction (_mm512_extractf64x4_pd, reached from Eigen's stableNorm);
# silenced for the peers' translation unit only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(peer_cases.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
# The flags the table's header reports: the build type's and the user's (e.g. -march=native).
string(TOUPPER "${CMAKE_BUILD_TYPE}" ROTKIT_SPEED_BUILD_TYPE)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${ROTKIT_SPEED_BUILD_TYPE}}" ROTKIT_SPEED_CXX_FLAGS)
target_compile_definitions(rotkit_speed PRIVATE ROTKIT_SPEED_CXX_FLAGS="${ROTKIT_SPEED_CXX_FLAGS}")

# Peers: each one only if found, mapped as in the accuracy report (bench/CMakeLists.txt).
rotkit_link_peers(rotkit_speed ROTKIT_SPEED)

# The pipeline once at N = 1000 (bench/speed/smoke.cmake): it checks every variant's output
# and that the scripts still read it, not the speed.
set(ROTKIT_SPEED_PYTHON /usr/bin/python3 CACHE FILEPATH "Python for scipy_bench.py and make_table.py")
add_test(NAME bench_speed_smoke
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:rotkit_speed> "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" -DPYTHON=${ROTKIT_SPEED_PYTHON}
                 -DDIR=${CMAKE_CURRENT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/smoke
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke.cmake)
