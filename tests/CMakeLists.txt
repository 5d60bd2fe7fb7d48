find_package(GTest REQUIRED)

add_executable(tensio_unit_tests
  unit/main.cpp
  unit/test_momentum.cpp
  unit/test_integration.cpp
  unit/test_interface.cpp
  unit/test_neighbors.cpp
  unit/test_scene.cpp
  unit/test_smoothing_kernels.cpp)
target_link_libraries(tensio_unit_tests PRIVATE tensio_core GTest::gtest)
target_compile_definitions(tensio_unit_tests PRIVATE TENSIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
tensio_warnings(tensio_unit_tests)
include(GoogleTest)
# discovered when CTest runs, not at build time: a CUDA build may be made where no GPU is
gtest_discover_tests(tensio_unit_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")

add_executable(h5compare tools/h5compare.cpp)
target_link_libraries(h5compare PRIVATE tensio_core)
tensio_warnings(h5compare)

set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/out)

# Bad input: the message names the file, line and key; exit status 2; nothing written.
function(tensio_bad_input name scene expect)
  add_test(NAME cli.bad_input.${name}
    COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DSCENE=${scene}
      -DOUT=${_out}/bad_${name} "-DEXPECT=${expect}" "-DSET=${ARGN}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_bad_input.cmake)
endfunction()
tensio_bad_input(unknown_key ${_data}/unknown_key.toml
  "unknown_key.toml:6:1: unknown key 'fluid.viscosity'")
tensio_bad_input(wrong_type ${_data}/wrong_type.toml
  "wrong_type.toml:3:1: geometry.radius: expected number \\(m\\), got a string")
tensio_bad_input(negative_dx ${_data}/negative_dx.toml
  "negative_dx.toml:4:1: geometry.dx: must be > 0 \\(m\\), got -0.0001")
tensio_bad_input(h_below_dx ${_data}/h_below_dx.toml
  "h_below_dx.toml:7:1: kernel.h_over_dx: gives h = 0.8 dx .*h must be at least dx")
tensio_bad_input(t_end_zero ${_data}/t_end_zero.toml
  "t_end_zero.toml:6:1: run.t_end: must be > 0 \\(s\\), got 0")
tensio_bad_input(both_supports ${_data}/both_supports.toml
  "both_supports.toml:6:1: kernel.support_over_dx and kernel.h_over_dx: give one of the two")
tensio_bad_input(syntax_error ${_data}/syntax_error.toml "syntax_error.toml:2:.*TOML syntax error")
tensio_bad_input(override_value ${_data}/base.toml "--set fluid.rho0=-5: fluid.rho0: must be > 0"
  fluid.rho0=-5)
tensio_bad_input(override_key ${_data}/base.toml "--set fluid.rho=5: unknown key 'fluid.rho'"
  fluid.rho=5)
tensio_bad_input(missing_file ${_data}/no_such_scene.toml "no_such_scene.toml: cannot read")

add_test(NAME cli.determinism_across_threads
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DCOMPARE=$<TARGET_FILE:h5compare>
    -DSCENE=${_data}/base.toml -DOUT=${_out}/determinism
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.cmake)
add_test(NAME cli.restart_is_bitwise
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DCOMPARE=$<TARGET_FILE:h5compare>
    -DSCENE=${_data}/base.toml -DOUT=${_out}/restart -DT=0.002 -DT2=0.004
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart.cmake)
add_test(NAME cli.run_writes_outputs
  COMMAND $<TARGET_FILE:tensio> run ${_data}/base.toml --out ${_out}/outputs --quiet)
add_test(NAME cli.xdmf_opens_every_dataset
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_xdmf.py ${_out}/outputs)
set_tests_properties(cli.xdmf_opens_every_dataset PROPERTIES DEPENDS cli.run_writes_outputs)
add_test(NAME cli.unstable_run_stops_and_keeps_outputs
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DSCENE=${_data}/leaves_domain.toml
    -DOUT=${_out}/unstable "-DREASON=particle left the domain"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_unstable.cmake)
set_tests_properties(cli.run_writes_outputs cli.determinism_across_threads cli.restart_is_bitwise
  cli.unstable_run_stops_and_keeps_outputs PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")

if(NOT TENSIO_BACKEND STREQUAL "CUDA")
  add_test(NAME cmake.rejects_kokkos_without_backend
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${_out}/backend_check
      "-DPREFIX=${CMAKE_PREFIX_PATH}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_backend_check.cmake)
endif()
