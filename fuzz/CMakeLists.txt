# libFuzzer targets for rotkit. A project of its own, configured with clang:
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

# The command-line tool (tools/rotkit): its library part (rotkit_cli_lib: run.cpp and the
# subcommands, everything but main.cpp) is built here with the fuzz flags, and fuzz_cli calls
# rotkit::cli::run(args, out, err) in-process (fuzz_cli.cpp). Built when CLI11 is available and
# the tool's sources exist.
set(ROTKIT_CLI_DIR ${ROTKIT_ROOT}/tools/rotkit)
find_package(CLI11 CONFIG QUIET)
if(CLI11_FOUND AND EXISTS ${ROTKIT_CLI_DIR}/cli.hpp)
  add_library(rotkit_cli_lib STATIC ${ROTKIT_CLI_DIR}/run.cpp ${ROTKIT_CLI_DIR}/convert.cpp ${ROTKIT_CLI_DIR}/rates.cpp)
  target_compile_features(rotkit_cli_lib PUBLIC cxx_std_17)
  target_include_directories(rotkit_cli_lib PUBLIC ${ROTKIT_ROOT}/include ${ROTKIT_CLI_DIR})
  target_link_libraries(rotkit_cli_lib PUBLIC Eigen3::Eigen CLI11::CLI11)
  # Without `batch`, `draw` and `plot` (the batch engine is not compiled here, and they read and
  # write files; tests/cli/test_batch_cli.py, test_draw_cli.py).
  target_compile_definitions(rotkit_cli_lib PRIVATE ROTKIT_VERSION="fuzz" ROTKIT_CLI_WITHOUT_BATCH)
  target_compile_options(rotkit_cli_lib PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                         -fno-omit-frame-pointer -Wall -Wextra -Wpedantic -Werror)

  add_executable(fuzz_cli fuzz_cli.cpp)
  target_include_directories(fuzz_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_cli PRIVATE rotkit_cli_lib)
  target_compile_options(fuzz_cli PRIVATE ${ROTKIT_FUZZ_FLAGS})
  target_link_options(fuzz_cli PRIVATE -fsanitize=fuzzer,address,undefined)
  list(APPEND ROTKIT_FUZZ_TARGETS fuzz_cli)

  # The CSV layer of `rotkit batch` (tools/rotkit/csv.cpp; no batch engine needed).
  add_executable(fuzz_csv fuzz_csv.cpp ${ROTKIT_CLI_DIR}/csv.cpp)
  target_include_directories(fuzz_csv PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_csv PRIVATE rotkit_cli_lib)
  target_compile_options(fuzz_csv PRIVATE ${ROTKIT_FUZZ_FLAGS})
  target_link_options(fuzz_csv PRIVATE -fsanitize=fuzzer,address,undefined)
  list(APPEND ROTKIT_FUZZ_TARGETS fuzz_csv)
endif()
