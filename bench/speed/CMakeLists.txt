# rotkit_speed: the speed benchmark of issue 9 (Google Benchmark). Every peer is optional:
# a peer not found at configure time is simply not a column of the table. Run it through
# scripts/bench.sh (bench/README.md).
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "rotkit_speed: Google Benchmark not found (Debian: libbenchmark-dev); the speed benchmark is not built")
  return()
endif()

add_executable(rotkit_speed main.cpp workload.cpp rotkit_cases.cpp peer_cases.cpp)
target_link_libraries(rotkit_speed PRIVATE rotkit::rotkit rotkit_dev_flags benchmark::benchmark)
# The flags the table's header reports: the build type's and the user's (e.g. -march=native).
string(TOUPPER "${CMAKE_BUILD_TYPE}" ROTKIT_SPEED_BUILD_TYPE)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${ROTKIT_SPEED_BUILD_TYPE}}" ROTKIT_SPEED_CXX_FLAGS)
target_compile_definitions(rotkit_speed PRIVATE ROTKIT_SPEED_CXX_FLAGS="${ROTKIT_SPEED_CXX_FLAGS}")

# Peers: each one only if found, mapped as in the accuracy report (bench/CMakeLists.txt).
rotkit_link_peers(rotkit_speed ROTKIT_SPEED)

