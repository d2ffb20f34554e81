# Runs one example (EXE) and requires: exit code 0, the summary line "all N checks passed", no
# "[FAILED]" line, and the key claim KEY (a regex) reported as "[ok]".
# EMULATOR: a cross build's emulator (CMAKE_CROSSCOMPILING_EMULATOR), empty otherwise.
execute_process(COMMAND ${EMULATOR} ${EXE} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${EXE} exited with ${rc}")
endif()
if(NOT out MATCHES "all [0-9]+ checks passed")
  message(FATAL_ERROR "${EXE}: no 'all N checks passed' line")
endif()
if(out MATCHES "\\[FAILED\\]")
  message(FATAL_ERROR "${EXE}: a check failed")
endif()
if(NOT out MATCHES "${KEY}")
  message(FATAL_ERROR "${EXE}: the key line /${KEY}/ is missing")
endif()
