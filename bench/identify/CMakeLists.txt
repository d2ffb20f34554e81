# rotkit_identify_speed: the speed of identify (Google Benchmark; bench/README.md). Built with the
# rest of the release build; not a test (a timing on a shared machine is no pass/fail).
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "rotkit_identify_speed: Google Benchmark not found (Debian: libbenchmark-dev); not built")
  return()
endif()

add_executable(rotkit_identify_speed main.cpp)
target_link_libraries(rotkit_identify_speed PRIVATE rotkit::rotkit rotkit_dev_flags benchmark::benchmark)
