# Run to t, restart from its checkpoint to 2t: the state at 2t equals a straight run's, bitwise.
# -DTENSIO=<program> -DCOMPARE=<h5compare> -DSCENE=<file> -DOUT=<dir> -DT=<t>
file(REMOVE_RECURSE "${OUT}")
function(run_tensio)
  execute_process(COMMAND "${TENSIO}" run "${SCENE}" --quiet ${ARGN} RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tensio run ${ARGN} failed (${rc}):\n${err}")
  endif()
endfunction()
run_tensio(--out "${OUT}/first" --set "run.t_end=${T}")
run_tensio(--out "${OUT}/second" --set "run.t_end=${T2}" --restart "${OUT}/first/checkpoint.h5")
run_tensio(--out "${OUT}/straight" --set "run.t_end=${T2}")
# the first run's stop at t wrote a snapshot and a diagnostics row that the straight run has not
execute_process(COMMAND "${COMPARE}" "${OUT}/second/checkpoint.h5" "${OUT}/straight/checkpoint.h5"
                --ignore snapshots --ignore history_ RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the restarted run's final state differs from the straight run's")
endif()
file(READ "${OUT}/second/summary.json" summary)
string(JSON steps_restarted GET "${summary}" steps)
file(READ "${OUT}/straight/summary.json" summary)
string(JSON steps_straight GET "${summary}" steps)
if(NOT steps_restarted EQUAL steps_straight)
  message(FATAL_ERROR "steps: restarted ${steps_restarted}, straight ${steps_straight}")
endif()
