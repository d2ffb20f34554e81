# One executable for all unit and property tests (tests/unit/*.cpp): keeps CI's build short.
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)

if(NOT ROTKIT_HAVE_BINARY128)  # cmake/binary128.cmake
  message(FATAL_ERROR "the unit tests need a binary128 type: a binary128 long double or g++'s __float128 with libquadmath")
endif()
file(GLOB ROTKIT_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(rotkit_tests ${ROTKIT_UNIT_SOURCES})
target_link_libraries(rotkit_tests PRIVATE rotkit::rotkit rotkit_dev_flags
                      GTest::gtest GTest::gtest_main rapidcheck rapidcheck_gtest
                      rotkit_binary128)  # binary128 references (test_bad_input_magnitudes.cpp)
target_include_directories(rotkit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME unit COMMAND rotkit_tests --gtest_brief=1 --gtest_filter=-Batch*)
set_tests_properties(unit PROPERTIES ENVIRONMENT "RC_PARAMS=seed=20261212 max_success=200")
# The batch engine chooses its instruction set once per process, capped by ROTKIT_SIMD, so its
# tests (unit/test_batch.cpp, named Batch*) run once per cap; a cap the machine lacks runs the
# best tier below it (each run prints its simd_level()). The caps of this architecture's tiers
# (tests/tiers/ uses the same list):
if(CMAKE_SYSTEM_PROCESSOR MATCHES "aarch64|arm64|ARM64")
  set(ROTKIT_SIMD_LEVELS scalar neon)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(ROTKIT_SIMD_LEVELS scalar sse2 avx2 avx512)
else()
  set(ROTKIT_SIMD_LEVELS scalar)
endif()
foreach(level IN LISTS ROTKIT_SIMD_LEVELS)
  add_test(NAME batch_simd_${level} COMMAND rotkit_tests --gtest_brief=1 --gtest_filter=Batch*)
  set_tests_properties(batch_simd_${level} PROPERTIES ENVIRONMENT "ROTKIT_SIMD=${level}")
endforeach()
# A cap that is no tier ("sse", a typo) is reported on stderr, naming the accepted values, and
# ignored; the engine still runs (LevelRespectsTheCap passes, its tier the uncapped best).
add_test(NAME batch_simd_unknown_cap COMMAND rotkit_tests --gtest_brief=1 --gtest_filter=BatchSimd.LevelRespectsTheCap)
set_tests_properties(batch_simd_unknown_cap PROPERTIES ENVIRONMENT "ROTKIT_SIMD=sse"
  PASS_REGULAR_EXPRESSION "ROTKIT_SIMD='sse' is not a tier \\(avx512, avx2, sse2, neon or scalar\\); ignored.*ROTKIT_SIMD=sse simd_level=[a-z0-9]+\n"
  FAIL_REGULAR_EXPRESSION "FAILED")

# Heap allocations on the valid-input paths (a separate executable: it replaces operator new).
# Not under the sanitizers, which own the allocator.
if(NOT ROTKIT_SANITIZE)
  add_executable(rotkit_alloc_tests ${CMAKE_CURRENT_SOURCE_DIR}/alloc/test_allocations.cpp)
  target_link_libraries(rotkit_alloc_tests PRIVATE rotkit::rotkit rotkit_dev_flags)
  add_test(NAME allocations COMMAND rotkit_alloc_tests)
  set_tests_properties(allocations PROPERTIES PASS_REGULAR_EXPRESSION "all allocation checks passed"
                       FAIL_REGULAR_EXPRESSION "FAILED")
endif()

# The command-line tool, driven as a user would (exit codes, text and JSON output).
if(TARGET rotkit_cli AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.py)
  add_test(NAME cli COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.py $<TARGET_FILE:rotkit_cli>)
  add_test(NAME cli_rates COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_rates.py $<TARGET_FILE:rotkit_cli>)
  # the bad input that used to get through the CLI, over sequences, formats and magnitudes
  add_test(NAME cli_bad_input
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_bad_input_cli.py $<TARGET_FILE:rotkit_cli>)
  # rotkit batch (CSV/TSV streaming conversion)
  add_test(NAME cli_batch
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_batch_cli.py $<TARGET_FILE:rotkit_cli>)
  # rotkit batch / plot on hostile files: half turns within --to all, huge column numbers, the
  # byte order mark, NUL and other bytes in messages
  add_test(NAME cli_batch_hostile
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_batch_hostile.py $<TARGET_FILE:rotkit_cli>)
  # the input modifiers of convert and batch (--inverse, --angles-by-axis, the JPL formats)
  add_test(NAME cli_modifiers
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_modifiers_cli.py $<TARGET_FILE:rotkit_cli>)
  # rotkit identify: one pair, CSV/TSV, text and JSON, exit codes, convert_args that fix the data
  add_test(NAME cli_identify
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_identify_cli.py $<TARGET_FILE:rotkit_cli>)
  # rotkit draw / rotkit plot, the SVG read back (elements, labels, projected frames, breaks)
  add_test(NAME cli_draw COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_draw_cli.py $<TARGET_FILE:rotkit_cli>)
  # every subcommand that writes a file: regular files, links, FIFOs, devices, long names, modes, signals
  add_test(NAME cli_output_files
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_output_files_cli.py $<TARGET_FILE:rotkit_cli>)
  # the plot picture as a function of columns in memory (tools/rotkit/plot.hpp), the SVG text escaping
  add_executable(rotkit_cli_render_tests ${CMAKE_CURRENT_SOURCE_DIR}/cli_unit/test_plot_render.cpp
                                         ${CMAKE_CURRENT_SOURCE_DIR}/cli_unit/test_svg_text.cpp)
  target_link_libraries(rotkit_cli_render_tests PRIVATE rotkit_cli_lib rotkit_dev_flags GTest::gtest GTest::gtest_main)
  add_test(NAME cli_plot_render COMMAND rotkit_cli_render_tests --gtest_brief=1)
  # A cross build's CLI runs under its emulator (tests/cli/harness.py reads ROTKIT_EMULATOR).
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " _emulator)
    set_tests_properties(cli cli_rates cli_bad_input cli_batch cli_batch_hostile cli_draw cli_output_files cli_modifiers
                         cli_identify PROPERTIES ENVIRONMENT "ROTKIT_EMULATOR=${_emulator}")
  endif()
endif()

# The batch engine's ISA tiers: each one's object in the library exports only its entry and
# shares no inline/template code with other objects (scripts/check-tier-symbols.sh), and each
# one's run-time check covers every -m extension it is really compiled with
# (scripts/check-tier-isa.cmake).
set(rotkit_binutils "NM=${CMAKE_NM}" "READELF=${CMAKE_READELF}" "AR=${CMAKE_AR}")
add_test(NAME batch_tier_symbols
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-tier-symbols.sh $<TARGET_FILE:rotkit_batch>)
set_tests_properties(batch_tier_symbols PROPERTIES ENVIRONMENT "${rotkit_binutils}")
add_test(NAME batch_tier_isa
         COMMAND ${CMAKE_COMMAND} -DCOMPILE_COMMANDS=${PROJECT_BINARY_DIR}/compile_commands.json
                 -DHEADER=${PROJECT_BINARY_DIR}/src/batch/generated/tier_isa.hpp "-DTIERS=sse2|avx2|avx512|neon"
                 -P ${PROJECT_SOURCE_DIR}/scripts/check-tier-isa.cmake)
# The same two checks on a Debug (-O0) build of the library alone, where the compiler emits
# an out-of-line copy of every inline helper (about a minute of compiling; not under the
# sanitizers nor when cross-compiling, whose builds run the release checks above).
if(NOT ROTKIT_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME batch_tier_symbols_debug
           COMMAND ${CMAKE_COMMAND} -DROTKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/tier-debug-work -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tiers/debug_symbols.cmake)
  set_tests_properties(batch_tier_symbols_debug PROPERTIES ENVIRONMENT "${rotkit_binutils}")
endif()

# find_package(rotkit) from a fresh install prefix, and add_subdirectory from the source tree.
if(NOT ROTKIT_SANITIZE)
  add_test(NAME consumer
           COMMAND ${CMAKE_COMMAND} -DROTKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
                   -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                   "-DTOOLCHAIN=${CMAKE_TOOLCHAIN_FILE}" "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
endif()
add_subdirectory(compile_fail)

# docs/architecture.md names only files, functions and kernels that exist (outside its batch section).
add_test(NAME docs_architecture
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_architecture.py ${PROJECT_SOURCE_DIR})

# The README's API tour compiles as written.
get_target_property(ROTKIT_EIGEN_INCLUDES Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME readme_api_tour
         COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/readme_api_tour.cpp -DCXX=${CMAKE_CXX_COMPILER}
                 "-DINCLUDES=${PROJECT_SOURCE_DIR}/include;${ROTKIT_EIGEN_INCLUDES}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/readme/run.cmake)

# Autodiff: the core and rotkit/so3.hpp on ceres::Jet, and the Ceres manifold (tests/jet/*.cpp).
# A separate executable: the Ceres headers are heavy, and rotkit_tests stays free of them.
# Not in the sanitizer build: it costs ~2 CPU minutes to compile, and the kernels it runs on
# jets are the ones rotkit_tests already runs under ASan + UBSan (CI's 30-minute budget).
# Ceres is optional: where it cannot be installed (Debian's libceres-dev:arm64 cannot sit beside
# the amd64 one, so the aarch64 cross build has none) the test is reported as skipped.
if(NOT ROTKIT_SANITIZE)
  find_package(Ceres QUIET)  # libceres-dev (scripts/install-deps.sh)
endif()
if(NOT ROTKIT_SANITIZE AND NOT Ceres_FOUND)
  message(STATUS "rotkit_jet_tests: Ceres not found; the autodiff (ceres::Jet) tests are skipped")
  add_test(NAME jet COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: Ceres (libceres-dev) not found for this target")
  set_tests_properties(jet PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED")
elseif(NOT ROTKIT_SANITIZE)
  file(GLOB ROTKIT_JET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/jet/*.cpp)
  add_executable(rotkit_jet_tests ${ROTKIT_JET_SOURCES})
  target_link_libraries(rotkit_jet_tests PRIVATE rotkit::rotkit rotkit_dev_flags Ceres::ceres GTest::gmock GTest::gtest
                        GTest::gtest_main)  # gmock: ceres/manifold_test_utils.h
  target_include_directories(rotkit_jet_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME jet COMMAND rotkit_jet_tests --gtest_brief=1)
endif()

# The same bits on every SIMD tier (tests/tiers/: the digest of every batch operation per tier).
add_subdirectory(tiers)
