# ctest batch_tier_symbols_debug: the batch engine alone, built as the Debug preset builds it
# (-O0 -g: every inline helper and template the tiers use is emitted out of line), then held
# to scripts/check-tier-symbols.sh and scripts/check-tier-isa.cmake like the release build.
# Only the rotkit_batch target is built, in WORK_DIR (kept, so a rerun recompiles nothing).
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}\n${out}\n${err}")
  endif()
  message("${out}")
endfunction()
set(build ${WORK_DIR}/build)
run(${CMAKE_COMMAND} -S ${ROTKIT_SOURCE_DIR} -B ${build} -DCMAKE_BUILD_TYPE=Debug
    -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DROTKIT_BUILD_TOOLS=OFF -DROTKIT_BUILD_TESTS=OFF
    -DROTKIT_BUILD_EXAMPLES=OFF -DROTKIT_BUILD_BENCH=OFF -DROTKIT_BUILD_PYTHON=OFF)
run(${CMAKE_COMMAND} --build ${build} --target rotkit_batch --parallel 2)
file(GLOB archive ${build}/src/batch/*rotkit_batch*)
run(bash ${ROTKIT_SOURCE_DIR}/scripts/check-tier-symbols.sh ${archive})
run(${CMAKE_COMMAND} -DCOMPILE_COMMANDS=${build}/compile_commands.json
    -DHEADER=${build}/src/batch/generated/tier_isa.hpp "-DTIERS=sse2|avx2|avx512|neon"
    -P ${ROTKIT_SOURCE_DIR}/scripts/check-tier-isa.cmake)
