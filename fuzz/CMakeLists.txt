# libFuzzer targets for rotkit (issue 4). A project of its own, configured with clang:
#
#   cmake -S fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build/fuzz -j2
#   bash scripts/run-fuzzers.sh            # builds as above, then runs every target for 30 s
#
# Each target is compiled with -fsanitize=fuzzer,address,undefined and
# -fno-sanitize-recover=all, so a crash, a sanitizer report or a violated invariant
# (fuzz_common.hpp: fail() traps) stops the run and libFuzzer saves the input.
cmake_minimum_required(VERSION 3.25)
project(rotkit_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
get_filename_component(ROTKIT_ROOT ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)

set(ROTKIT_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer -Wall -Wextra -Wpedantic -Werror)

set(ROTKIT_FUZZ_TARGETS fuzz_euler_sequence fuzz_matrix fuzz_to_euler fuzz_rotvec fuzz_slerp)
foreach(t ${ROTKIT_FUZZ_TARGETS})
  add_executable(${t} ${t}.cpp)
  target_compile_features(${t} PRIVATE cxx_std_17)
  target_include_directories(${t} PRIVATE ${ROTKIT_ROOT}/include ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${t} PRIVATE Eigen3::Eigen)
  target_compile_options(${t} PRIVATE ${ROTKIT_FUZZ_FLAGS})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

# The command-line tool (tools/rotkit): its sources are compiled in with main renamed, so the
# target drives the real CLI11 application in-process (fuzz_cli.cpp). Built when CLI11 is
# available and the tool's sources exist.
file(GLOB ROTKIT_CLI_SOURCES ${ROTKIT_ROOT}/tools/rotkit/*.cpp)
find_package(CLI11 CONFIG QUIET)
if(CLI11_FOUND AND ROTKIT_CLI_SOURCES)
  add_executable(fuzz_cli fuzz_cli.cpp ${ROTKIT_CLI_SOURCES})
  target_compile_features(fuzz_cli PRIVATE cxx_std_17)
  target_include_directories(fuzz_cli PRIVATE ${ROTKIT_ROOT}/include ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_cli PRIVATE Eigen3::Eigen CLI11::CLI11)
  target_compile_options(fuzz_cli PRIVATE ${ROTKIT_FUZZ_FLAGS})
  target_link_options(fuzz_cli PRIVATE -fsanitize=fuzzer,address,undefined)
  set_source_files_properties(${ROTKIT_ROOT}/tools/rotkit/main.cpp PROPERTIES COMPILE_DEFINITIONS
                              "main=rotkit_cli_main;ROTKIT_VERSION=\"fuzz\"")
  list(APPEND ROTKIT_FUZZ_TARGETS fuzz_cli)
endif()
