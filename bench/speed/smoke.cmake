# ctest bench_speed_smoke: the whole speed pipeline at a tiny N, so that none of it can rot —
# rotkit_speed (every variant once, outputs checked against rotkit's scalar API: exit 1 on a
# mismatch), scipy_bench.py (a note and exit 0 when scipy is missing) and make_table.py.
# It does not judge speed.
#   cmake -DEXE=... [-DEMULATOR=<a cross build's emulator>] -DPYTHON=... -DDIR=<bench/speed source> -DWORK=<scratch dir> -P smoke.cmake
file(MAKE_DIRECTORY ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "bench_speed_smoke: `${cmd}` failed (${rc})")
  endif()
endfunction()
run(${EMULATOR} ${EXE} --n=1000 --benchmark_min_time=0.001 --benchmark_out=${WORK}/speed.json --benchmark_out_format=json)
run(${PYTHON} ${DIR}/scipy_bench.py --n 1000 --repetitions 1 --out ${WORK}/scipy.json)
run(${PYTHON} ${DIR}/make_table.py --out ${WORK}/table.md ${WORK}/speed.json ${WORK}/scipy.json)
