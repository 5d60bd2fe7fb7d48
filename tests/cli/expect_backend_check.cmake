# Configuring against a Kokkos that lacks the requested backend fails with a clear message.
# -DSOURCE=<tensio source> -DBUILD=<scratch dir> -DPREFIX=<Kokkos prefix without CUDA>
file(REMOVE_RECURSE "${BUILD}")
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE}" -B "${BUILD}" -DTENSIO_BACKEND=CUDA
                        "-DCMAKE_PREFIX_PATH=${PREFIX}" -DTENSIO_BUILD_TESTS=OFF
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REMOVE_RECURSE "${BUILD}")
if(rc EQUAL 0)
  message(FATAL_ERROR "configuring for CUDA against a Kokkos without it succeeded")
endif()
string(REGEX REPLACE "[ \n]+" " " err "${err}") # CMake wraps the message by path length
if(NOT err MATCHES "backends .*OPENMP.* not CUDA")
  message(FATAL_ERROR "unexpected message:\n${err}")
endif()
