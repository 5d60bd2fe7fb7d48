# The same run with OMP_NUM_THREADS=1 and 2 writes bitwise identical snapshots, checkpoints (with
# their diagnostics series) and diagnostics.csv: the diagnostics' sums are reproducible
# (kernels/reproducible_sum.hpp).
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
  execute_process(COMMAND "${COMPARE}" "${OUT}/t1/${file}" "${OUT}/t2/${file}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${file} differs between 1 and 2 threads")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT}/t1/diagnostics.csv"
                        "${OUT}/t2/diagnostics.csv" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "diagnostics.csv differs between 1 and 2 threads")
endif()
