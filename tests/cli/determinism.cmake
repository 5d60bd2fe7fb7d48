# The same run with OMP_NUM_THREADS=1 and 2 writes bitwise identical snapshots and checkpoint
# states.
# -DTENSIO=<program> -DCOMPARE=<h5compare> -DSCENE=<file> -DOUT=<dir> [-DSET=<key=value>]
file(REMOVE_RECURSE "${OUT}")
set(extra)
if(DEFINED SET)
  set(extra --set "${SET}")
endif()
foreach(threads 1 2)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=${threads}
                          "${TENSIO}" run "${SCENE}" --out "${OUT}/t${threads}" --quiet ${extra}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run with ${threads} threads failed (${rc}):\n${err}")
  endif()
endforeach()
file(GLOB snapshots RELATIVE "${OUT}/t1" "${OUT}/t1/*.h5")
list(LENGTH snapshots count)
if(count LESS 3)
  message(FATAL_ERROR "expected several snapshots, found ${count}")
endif()
foreach(file ${snapshots})
  # the checkpoint's diagnostics series holds sums whose last bits may depend on the thread count
  execute_process(COMMAND "${COMPARE}" "${OUT}/t1/${file}" "${OUT}/t2/${file}" --ignore history_
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${file} differs between 1 and 2 threads")
  endif()
endforeach()
