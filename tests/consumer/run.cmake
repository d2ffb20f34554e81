# Installs rotkit into a fresh prefix, builds tests/consumer against it with find_package,
# then again with add_subdirectory, and runs both programs. A cross build passes its
# TOOLCHAIN file (every configure gets it) and its EMULATOR (the programs run under it).
file(REMOVE_RECURSE ${WORK_DIR})
set(target -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
if(TOOLCHAIN)
  set(target -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN})
endif()
# The consumer's own code with FMA instructions where the host has them (x86-64's portable
# default has none; aarch64 always has): the scalar API must not be contracted there either.
set(consumer_flags "")
if(NOT TOOLCHAIN AND EXISTS /proc/cpuinfo)
  file(READ /proc/cpuinfo cpuinfo)
  if(cpuinfo MATCHES "flags[^\n]* fma " AND CMAKE_HOST_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    set(consumer_flags -DCMAKE_CXX_FLAGS=-mfma)
  endif()
endif()
set(prefix ${WORK_DIR}/prefix)
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} -S ${ROTKIT_SOURCE_DIR} -B ${WORK_DIR}/rotkit-build ${target} -DCMAKE_INSTALL_PREFIX=${prefix}
    -DROTKIT_BUILD_TOOLS=OFF -DROTKIT_BUILD_TESTS=OFF -DROTKIT_BUILD_EXAMPLES=OFF -DROTKIT_BUILD_BENCH=OFF
    -DROTKIT_BUILD_PYTHON=OFF)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/rotkit-build --parallel 2)  # the batch engine is compiled
run(${CMAKE_COMMAND} --install ${WORK_DIR}/rotkit-build)
foreach(mode installed subdirectory)
  if(mode STREQUAL "installed")
    set(extra -DCMAKE_PREFIX_PATH=${prefix})
  else()
    set(extra -DROTKIT_SOURCE_TREE=${ROTKIT_SOURCE_DIR})
  endif()
  run(${CMAKE_COMMAND} -S ${ROTKIT_SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/${mode}
      ${target} ${consumer_flags} ${extra})
  run(${CMAKE_COMMAND} --build ${WORK_DIR}/${mode} --parallel 2)
  run(${EMULATOR} ${WORK_DIR}/${mode}/app)
  if(NOT last_output MATCHES "^0.3 0.2 0.1\n0.3 0.2 0.1\nscalar API = batch scalar tier \\(scalar\\): 1000 of 1000 identical\n$")
    message(FATAL_ERROR "consumer (${mode}) printed '${last_output}', expected '0.3 0.2 0.1' twice (scalar API, batch engine) and 1000 of 1000 identical")
  endif()
  message(STATUS "consumer via ${mode}: ${last_output}")
endforeach()
