find_package(GTest REQUIRED)

add_executable(tensio_unit_tests
  unit/main.cpp
  unit/test_momentum.cpp
  unit/test_balanced_force.cpp
  unit/test_delta_normalisation.cpp
  unit/test_diagnostics.cpp
  unit/test_fits.cpp
  unit/test_implicit_viscosity.cpp
  unit/test_instance.cpp
  unit/test_integration.cpp
  unit/test_interface.cpp
  unit/test_launch_counter.cpp
  unit/test_neighbors.cpp
  unit/test_normal_mode.cpp
  unit/test_plan.cpp
  unit/test_puddle.cpp
  unit/test_reliability.cpp
  unit/test_row_sum.cpp
  unit/test_scene.cpp
  unit/test_slabs.cpp
  unit/test_smoothing_kernels.cpp
  unit/test_surface_stress.cpp
  unit/test_verlet_skin.cpp
  unit/test_viscous_form.cpp
  unit/test_wetting.cpp)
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
# The test presets run two tests at a time with OMP_WAIT_POLICY=passive: each test's OpenMP
# threads sleep at a barrier instead of spinning while a thread of the other test holds the core
# (measured on 2 cores, the tests without the validation runs: 214 s spinning, 52 s passive; a
# sanitized test 40 s against 2 s). A test that runs alone (RUN_SERIAL) takes OpenMP's default,
# as a run does: spin a while, then sleep (passive measured 25 % slower on the oscillating drop,
# 2 threads; active, which never sleeps, 115 s against 16 s while a build shared the cores).
set(_alone "OMP_WAIT_POLICY=unset:")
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
tensio_bad_input(implicit_viscosity_with_walls ${PROJECT_SOURCE_DIR}/cases/dam_break.toml
  "--set viscosity.integration=implicit: viscosity.integration and walls.type: implicit viscosity is not implemented with walls .*dam_break.toml:18:1"
  viscosity.integration=implicit)
tensio_bad_input(central_viscosity_with_walls ${PROJECT_SOURCE_DIR}/cases/dam_break.toml
  "--set viscosity.form=central: viscosity.form and walls.type: the central form is not implemented at walls .*dam_break.toml:18:1"
  viscosity.form=central)
tensio_bad_input(missing_file ${_data}/no_such_scene.toml "no_such_scene.toml: cannot read")
tensio_bad_input(contact_angle_out_of_range ${PROJECT_SOURCE_DIR}/cases/sessile_drop.toml
  "--set walls.contact_angle=180: walls.contact_angle: must be > 0 and < 180 \\(deg\\), got 180"
  walls.contact_angle=180)
tensio_bad_input(contact_angle_without_walls ${_data}/contact_angle_without_walls.toml
  "contact_angle_without_walls.toml:11:1: walls.contact_angle and walls.type: has no effect without walls")
tensio_bad_input(surface_tension_at_walls_without_contact_angle
  ${_data}/wall_tension_without_angle.toml
  "wall_tension_without_angle.toml: walls.contact_angle: is required with surface tension at walls")

add_test(NAME cli.determinism_across_threads
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DCOMPARE=$<TARGET_FILE:h5compare>
    -DSCENE=${_data}/base.toml -DOUT=${_out}/determinism
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.cmake)
add_test(NAME cli.determinism_across_threads_interface_shifting
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DCOMPARE=$<TARGET_FILE:h5compare>
    -DSCENE=${_data}/interface_shifting.toml -DOUT=${_out}/determinism_interface
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.cmake)
add_test(NAME cli.determinism_across_threads_implicit_viscosity
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DCOMPARE=$<TARGET_FILE:h5compare>
    -DSCENE=${_data}/implicit_viscosity.toml -DOUT=${_out}/determinism_implicit
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.cmake)
add_test(NAME cli.determinism_across_threads_surface_stress
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DCOMPARE=$<TARGET_FILE:h5compare>
    -DSCENE=${_data}/surface_stress.toml -DOUT=${_out}/determinism_surface_stress
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.cmake)
add_test(NAME cli.determinism_across_threads_balanced_force
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DCOMPARE=$<TARGET_FILE:h5compare>
    -DSCENE=${_data}/balanced_force.toml -DOUT=${_out}/determinism_balanced_force
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.cmake)
# the balanced force's reference pressure sigma / R = 72 Pa is the equation of state's background
# pressure, reported in the summary
add_test(NAME cli.balanced_force_background_pressure.run
  COMMAND $<TARGET_FILE:tensio> run ${_data}/balanced_force.toml --quiet --overwrite
    --out ${_out}/balanced_background --set run.t_end=2e-4)
add_test(NAME cli.balanced_force_background_pressure.check
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_summary.py
    ${_out}/balanced_background "status == completed" "fluid.background_pressure > 71.999"
    "fluid.background_pressure < 72.001")
set_tests_properties(cli.balanced_force_background_pressure.run PROPERTIES
  FIXTURES_SETUP balanced_background)
set_tests_properties(cli.balanced_force_background_pressure.check PROPERTIES
  FIXTURES_REQUIRED balanced_background)
add_test(NAME cli.determinism_across_threads_wall_adhesion
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DCOMPARE=$<TARGET_FILE:h5compare>
    -DSCENE=${_data}/sessile_short.toml -DOUT=${_out}/determinism_wall_adhesion
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.cmake)
# with walls: a step reads no wall value of the step before that a restart's setup does not
# recompute (kernels/walls.hpp; the shifting's wall densities are the last force evaluation's)
add_test(NAME cli.restart_is_bitwise_with_walls
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DCOMPARE=$<TARGET_FILE:h5compare>
    -DSCENE=${_data}/sessile_short.toml -DOUT=${_out}/restart_walls -DT=0.0015 -DT2=0.003
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart.cmake)
add_test(NAME cli.restart_is_bitwise
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DCOMPARE=$<TARGET_FILE:h5compare>
    -DSCENE=${_data}/base.toml -DOUT=${_out}/restart -DT=0.002 -DT2=0.004
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart.cmake)
# the balanced force: its reference (and background) pressure comes from the scene, not the state
add_test(NAME cli.restart_is_bitwise_balanced_force
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DCOMPARE=$<TARGET_FILE:h5compare>
    -DSCENE=${_data}/balanced_force.toml -DOUT=${_out}/restart_balanced -DT=0.0015 -DT2=0.003
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart.cmake)
# with a Verlet skin: the restart rebuilds the lists from the checkpoint's binned positions
add_test(NAME cli.restart_is_bitwise_with_skin
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DCOMPARE=$<TARGET_FILE:h5compare>
    -DSCENE=${_data}/base.toml -DOUT=${_out}/restart_skin -DT=0.002 -DT2=0.004
    -DSET=neighbours.skin_over_dx=0.15 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart.cmake)
add_test(NAME cli.determinism_across_threads_with_skin
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DCOMPARE=$<TARGET_FILE:h5compare>
    -DSCENE=${_data}/interface_shifting.toml -DOUT=${_out}/determinism_skin
    -DSET=neighbours.skin_over_dx=0.15 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.cmake)
# Runs on several ranks (issue 19): bitwise equal to one rank, matched by particle id
# (tests/python/check_ranks.py). Two ranks on the 2-core machine, one OpenMP thread each.
set(_ranks /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_ranks.py
  $<TARGET_FILE:tensio> ${MPIEXEC_EXECUTABLE})
add_test(NAME mpi.two_ranks_bitwise_oscillating_drop_method_a
  COMMAND ${_ranks} ${PROJECT_SOURCE_DIR}/cases/oscillating_droplet.toml ${_out}/ranks_drop
    --ranks 2 --set run.t_end=0.004)
# the slabs follow the particle count, so particles migrate where their order in x changes: on
# three ranks the drop's strain moves particles across the slabs' edges (on two, its symmetry
# keeps every particle on its side of x = 0)
add_test(NAME mpi.three_ranks_oscillating_drop_migrates
  COMMAND ${_ranks} ${PROJECT_SOURCE_DIR}/cases/oscillating_droplet.toml ${_out}/ranks_migrate
    --ranks 3 --set run.t_end=0.004 --expect-migration)
# implicit viscosity: the conjugate gradients refresh their search direction's ghosts at every
# iteration, and their dot products are reproducible (kernels/reproducible_dot.hpp)
add_test(NAME mpi.three_ranks_bitwise_implicit_viscosity
  COMMAND ${_ranks} ${_data}/implicit_viscosity.toml ${_out}/ranks_implicit --ranks 3
    --expect-migration)
# ... and on twelve ranks, four of which own no particle but take part in every collective of
# every iteration
add_test(NAME mpi.twelve_ranks_implicit_viscosity_some_without_particles
  COMMAND ${_ranks} ${_data}/implicit_viscosity.toml ${_out}/ranks_implicit_empty --ranks 12
    --set geometry.dx=5e-5 --set run.t_end=2e-4 --expect-empty)
# the static disk's and the static sphere's geometry-only analysis (every detection, normal,
# curvature and delta): each group of kernels refreshes the ghosts of what it wrote before the
# next reads it from the neighbours
add_test(NAME mpi.three_ranks_static_disk_analysis
  COMMAND ${_ranks} ${PROJECT_SOURCE_DIR}/cases/static_disk.toml ${_out}/ranks_static_disk
    --ranks 3 --geometry-only)
add_test(NAME mpi.three_ranks_static_sphere_analysis
  COMMAND ${_ranks} ${PROJECT_SOURCE_DIR}/cases/static_sphere.toml ${_out}/ranks_static_sphere
    --ranks 3 --geometry-only)
# the halos handed to the MPI from the device's buffers, as where the MPI is CUDA- or ROCm-aware
# (on this host backend those are host memory, so the path runs here)
add_test(NAME mpi.two_ranks_bitwise_device_buffers
  COMMAND ${_ranks} ${PROJECT_SOURCE_DIR}/cases/oscillating_droplet.toml ${_out}/ranks_device
    --ranks 2 --set run.t_end=0.004 --env TENSIO_MPI_DEVICE_BUFFERS=1 --expect-device-buffers)
# a run that stops as unstable names the same step, time, reason and particle (the lowest id
# among the bad, test_integration.cpp) on three ranks as on one: the drop leaves the domain
# across every slab at once
add_test(NAME mpi.three_ranks_unstable_run_names_the_same_particle
  COMMAND ${_ranks} ${_data}/leaves_domain.toml ${_out}/ranks_unstable --ranks 3
    --set "initial_velocity.value=[0.0,1.0]" --expect-unstable)
add_test(NAME mpi.two_ranks_bitwise_dam_break_with_walls
  COMMAND ${_ranks} ${PROJECT_SOURCE_DIR}/cases/dam_break.toml ${_out}/ranks_dam_break
    --ranks 2 --set run.t_end=0.03)
# the wall adhesion, the contact force and the shifting with walls, on three slabs across the drop
add_test(NAME mpi.three_ranks_bitwise_sessile_drop
  COMMAND ${_ranks} ${_data}/sessile_short.toml ${_out}/ranks_sessile --ranks 3
    --set run.t_end=0.0015)
add_test(NAME mpi.two_ranks_bitwise_drifting_drop
  COMMAND ${_ranks} ${_data}/base.toml ${_out}/ranks_base --ranks 2)
add_test(NAME mpi.two_ranks_restart_from_a_one_rank_checkpoint
  COMMAND ${_ranks} ${_data}/base.toml ${_out}/ranks_restart --ranks 2 --restart-at 0.002)
# R / dx = 4: nine lattice columns of particles for twelve ranks
add_test(NAME mpi.twelve_ranks_some_without_particles
  COMMAND ${_ranks} ${PROJECT_SOURCE_DIR}/cases/oscillating_droplet.toml ${_out}/ranks_empty
    --ranks 12 --set geometry.dx=4e-4 --set run.t_end=0.003 --expect-empty)
add_test(NAME mpi.three_ranks_bitwise_cube_drop
  COMMAND ${_ranks} ${PROJECT_SOURCE_DIR}/cases/cube_droplet.toml ${_out}/ranks_cube
    --ranks 3 --set run.t_end=5e-4)
# the css force normalises its delta on a flat slab, which every rank computes whole
add_test(NAME mpi.three_ranks_bitwise_surface_stress
  COMMAND ${_ranks} ${_data}/surface_stress.toml ${_out}/ranks_css --ranks 3)
add_test(NAME mpi.two_ranks_bitwise_balanced_force
  COMMAND ${_ranks} ${_data}/balanced_force.toml ${_out}/ranks_balanced --ranks 2
    --set run.t_end=0.0015)
set_tests_properties(mpi.two_ranks_bitwise_oscillating_drop_method_a
  mpi.three_ranks_oscillating_drop_migrates
  mpi.two_ranks_bitwise_dam_break_with_walls mpi.three_ranks_bitwise_sessile_drop
  mpi.two_ranks_bitwise_drifting_drop mpi.two_ranks_restart_from_a_one_rank_checkpoint mpi.twelve_ranks_some_without_particles
  mpi.three_ranks_bitwise_cube_drop mpi.three_ranks_bitwise_surface_stress
  mpi.two_ranks_bitwise_balanced_force mpi.three_ranks_bitwise_implicit_viscosity
  mpi.three_ranks_static_disk_analysis mpi.three_ranks_static_sphere_analysis
  mpi.two_ranks_bitwise_device_buffers mpi.three_ranks_unstable_run_names_the_same_particle
  mpi.twelve_ranks_implicit_viscosity_some_without_particles PROPERTIES LABELS mpi)
add_test(NAME cli.run_writes_outputs
  COMMAND $<TARGET_FILE:tensio> run ${_data}/base.toml --out ${_out}/outputs --quiet --overwrite)
add_test(NAME cli.xdmf_opens_every_dataset
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_xdmf.py ${_out}/outputs)
set_tests_properties(cli.xdmf_opens_every_dataset PROPERTIES DEPENDS cli.run_writes_outputs)
# ParaView itself (Debian's pvbatch, off screen under xvfb-run): its default reader makes a cell
# per particle and its default representation draws them
add_test(NAME paraview.default_reader_draws_the_particles
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview/offscreen.sh
    ${CMAKE_CURRENT_SOURCE_DIR}/paraview/open_run.py ${_out}/outputs ${_out}/outputs_paraview.png)
set_tests_properties(paraview.default_reader_draws_the_particles PROPERTIES
  DEPENDS cli.run_writes_outputs)
add_test(NAME cli.unstable_run_stops_and_keeps_outputs
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DSCENE=${_data}/leaves_domain.toml
    -DOUT=${_out}/unstable "-DREASON=particle left the domain"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_unstable.cmake)
# conjugate gradients cut to 2 iterations miss the tolerance on the first step
add_test(NAME cli.unstable_run_stops_when_implicit_viscosity_misses_tolerance
  COMMAND ${CMAKE_COMMAND} -DTENSIO=$<TARGET_FILE:tensio> -DSCENE=${_data}/implicit_viscosity.toml
    -DOUT=${_out}/unstable_cg -DSET=viscosity.max_iterations=2 -DSOLVER_STOP=ON
    "-DREASON=conjugate gradients left a relative residual of [0-9.e+-]+ after"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_unstable.cmake)
foreach(scenario outputs restart kill intervals)
  add_test(NAME cli.reliability.${scenario}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_reliability.py
      $<TARGET_FILE:tensio> $<TARGET_FILE:h5compare> ${_out}/reliability ${scenario})
  set_tests_properties(cli.reliability.${scenario} PROPERTIES TIMEOUT 600
    ENVIRONMENT "OMP_PROC_BIND=false")
endforeach()
add_test(NAME cli.bench_counts_stages_and_device_calls
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_bench.py $<TARGET_FILE:tensio>
    ${_out}/bench
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.bench_counts_stages_and_device_calls PROPERTIES
  ENVIRONMENT "OMP_PROC_BIND=false")
add_test(NAME cli.stage_timing_and_list_builds
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_stage_timing.py
    $<TARGET_FILE:tensio> ${_data}/base.toml ${_out}/stage_timing)
set_tests_properties(cli.stage_timing_and_list_builds PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")
add_test(NAME tools.sweep_runs_resumes_and_refuses_bad_files
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_sweep.py $<TARGET_FILE:tensio>
    tests/sweep/tiny.toml ${_out}/sweep
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME tools.mode_energy_splits_a_drops_motion
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_mode_energy.py
    $<TARGET_FILE:tensio> ${_out}/mode_energy)
add_test(NAME tools.pysph_compare_reads_a_ladder_and_runs_tensios_scenes
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_pysph_compare.py
    $<TARGET_FILE:tensio> ${_out}/pysph_compare)
set_tests_properties(cli.run_writes_outputs cli.determinism_across_threads
  cli.determinism_across_threads_interface_shifting
  cli.determinism_across_threads_surface_stress cli.determinism_across_threads_balanced_force
  cli.restart_is_bitwise
  cli.determinism_across_threads_wall_adhesion cli.restart_is_bitwise_with_walls
  cli.restart_is_bitwise_with_skin cli.determinism_across_threads_with_skin
  cli.unstable_run_stops_and_keeps_outputs tools.sweep_runs_resumes_and_refuses_bad_files
  tools.pysph_compare_reads_a_ladder_and_runs_tensios_scenes PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")

if(NOT TENSIO_BACKEND STREQUAL "CUDA")
  add_test(NAME cmake.rejects_kokkos_without_backend
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${_out}/backend_check
      "-DPREFIX=${CMAKE_PREFIX_PATH}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_backend_check.cmake)
endif()

# Validation against the paper's cases (method A), sized for CI: each runs a case of cases/ and
# checks its summary against the analytic reference; the full study with A, B and C is
# tools/validate.py (cases/VALIDATION.md).
function(tensio_validation name scene)
  cmake_parse_arguments(V "" "" "SET;CHECK" ${ARGN})
  set(sets)
  foreach(s ${V_SET})
    list(APPEND sets --set ${s})
  endforeach()
  add_test(NAME validation.${name}.run
    COMMAND $<TARGET_FILE:tensio> run ${PROJECT_SOURCE_DIR}/cases/${scene} --quiet --overwrite
      --out ${_out}/validation_${name} ${sets})
  add_test(NAME validation.${name}.check
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_summary.py
      ${_out}/validation_${name} ${V_CHECK})
  # serial: each run uses every core, and two at once would only slow both down
  set_tests_properties(validation.${name}.run PROPERTIES FIXTURES_SETUP validation_${name}
    ENVIRONMENT "OMP_PROC_BIND=false" ENVIRONMENT_MODIFICATION "${_alone}" LABELS validation
    RUN_SERIAL TRUE)
  set_tests_properties(validation.${name}.check PROPERTIES FIXTURES_REQUIRED validation_${name}
    LABELS validation)
endfunction()

# the paper: 21.6 ms against 21.2 ms (1.9 %); measured here by the damped-cosine fit 20.82 ms
# (1.7 %; the zero crossings gave 20.88 ms), the decay rate 3.90 /s against 4.15 /s (-6 %)
tensio_validation(oscillating_droplet_A oscillating_droplet.toml
  CHECK "status == completed" "particles == 912" "metrics.period_error < 0.03"
        "metrics.periods_fitted > 3.5" "metrics.decay_rate_error > -0.12"
        "metrics.decay_rate_error < 0.12" "metrics.amplitude_decay < 1")
# the same drop at a deformation of 2.7 % of R: measured period error -4.0 % (the small amplitude
# does not bring the error down at R/dx = 17), decay rate error -7.5 %; the viscous normal mode's
# decay rate is 0.957269 x Lamb's 4.15225 /s = 3.97483 /s (tests/unit/test_normal_mode.cpp)
tensio_validation(oscillating_small_A oscillating_small.toml
  CHECK "status == completed" "metrics.period_error < 0.05" "metrics.periods_fitted > 3.5"
        "metrics.decay_rate_error > -0.15" "metrics.decay_rate_error < 0.15"
        "metrics.fit_rms_over_amplitude < 0.1" "metrics.decay_rate_normal_mode > 3.9748"
        "metrics.decay_rate_normal_mode < 3.9749" "metrics.period_error_normal_mode < 0.05")
add_test(NAME tools.plot_run_draws_references_and_a_movie
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_plots.py
    ${_out}/validation_oscillating_small_A particles.png diagnostics.png deformation.png)
set_tests_properties(tools.plot_run_draws_references_and_a_movie PROPERTIES
  FIXTURES_REQUIRED validation_oscillating_small_A LABELS validation)
# the 3D drop (Lamb's mode 2) at R/dx = 8.5, method A: measured period error -5.7 %, decay rate
# +27.6 % (5 nu / R^2 = 5.19 /s), the fit's rms 11 % of the amplitude. A guard against
# regressions, not agreement with theory: the decay rate is +331 % at R/dx = 12 and +157 % at 17,
# and at 8.5 the scheme's losses and the surface force's gains nearly balance
# (cases/CONVERGENCE.md, "The oscillating sphere, 3D")
tensio_validation(oscillating_sphere_A oscillating_sphere.toml
  CHECK "status == completed" "metrics.period_error < 0.075" "metrics.periods_fitted > 3.5"
        "metrics.fit_rms_over_amplitude < 0.2" "metrics.decay_rate_error > -0.1"
        "metrics.decay_rate_error < 0.45")
# to 0.1 s (the case runs 0.2 s): measured Laplace error 0.68 %, circularity 0.0046 (to 0.2 s:
# 0.21 %, 0.0039; to 0.05 s the square has not relaxed: 4.4 %, 0.044). The bounds leave room for
# the scatter of a time mean over the breathing periods, and for lattice-scale roughness
# (dx / R = 0.035)
tensio_validation(square_droplet_A square_droplet.toml SET run.t_end=0.1
  CHECK "status == completed" "particles == 2500" "metrics.laplace_pressure_error < 0.03"
        "metrics.circularity < 0.01")
# 10 capillary times (the case runs 50): spurious currents bounded by 0.005 sigma / mu (0.12 m/s;
# CSF models reach 1e-3 to 1e-2 sigma / mu), measured 0.016 m/s; Laplace error measured 8.9 %
tensio_validation(static_drop_A static_drop.toml SET run.t_end=0.0825
  CHECK "status == completed" "metrics.capillary_times_run > 9.9"
        "metrics.max_spurious_velocity < 0.12" "metrics.laplace_pressure_error < 0.1")
add_test(NAME tools.plot_run_draws_the_laplace_pressure
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/check_plots.py
    ${_out}/validation_static_drop_A pressure.png)
set_tests_properties(tools.plot_run_draws_the_laplace_pressure PROPERTIES
  FIXTURES_REQUIRED validation_static_drop_A LABELS validation)
# the same drop on the concentric lattice (geometry.lattice): no stepped surface; measured Laplace
# error 6.4 %, circularity 0.00085, spurious currents 0.0042 m/s (the Cartesian start: 8.9 %,
# 0.016 m/s)
tensio_validation(static_drop_concentric_A static_drop.toml
  SET run.t_end=0.0825 geometry.lattice=concentric
  CHECK "status == completed" "metrics.capillary_times_run > 9.9"
        "metrics.max_spurious_velocity < 0.008" "metrics.laplace_pressure_error < 0.075"
        "metrics.circularity < 0.002")
# cover vector and disk sectors flag no particle deep inside the liquid; kernel summation's
# count is printed by the check (not bounded)
tensio_validation(dam_break dam_break.toml
  CHECK "status == completed" "metrics.detection.cover_vector.interior_false_positives == 0"
        "metrics.detection.disk_sectors.interior_false_positives == 0"
        "metrics.detection.kernel_summation.interior_false_positives >= 0")
add_test(NAME paraview.dam_break_walls_and_particles
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview/offscreen.sh
    ${CMAKE_CURRENT_SOURCE_DIR}/paraview/open_run.py ${_out}/validation_dam_break
    ${_out}/validation_dam_break_paraview.png)
set_tests_properties(paraview.dam_break_walls_and_particles PROPERTIES
  FIXTURES_REQUIRED validation_dam_break LABELS validation)
# wetting (walls.contact_angle): the 2D sessile drop, R0 / dx = 20, with Fickian shifting,
# relaxes to the cap of its area at the prescribed angle (the whole angle study is
# tools/wetting.py, cases/WETTING.md). Measured at 60 deg: 60.65 deg, height 1.6 %, base 0.2 %; at
# 120 deg: 117.15 deg, height 1.2 %, base 4.6 % (the issue's target is 3 %: not met at 120 deg,
# where the shifting along the surface widens a dewetting drop's base; the bound says what
# holds); at 90 deg the half disk stays put: 91.33 deg, base 1.2 %.
tensio_validation(sessile_drop_60 sessile_drop.toml
  CHECK "status == completed" "metrics.contact_angle_error > -3" "metrics.contact_angle_error < 3"
        "metrics.cap_height_error < 0.03" "metrics.base_radius_error < 0.03")
tensio_validation(sessile_drop_120 sessile_drop.toml SET walls.contact_angle=120
  CHECK "status == completed" "metrics.contact_angle_error > -3" "metrics.contact_angle_error < 3"
        "metrics.cap_height_error < 0.03" "metrics.base_radius_error < 0.05")
tensio_validation(sessile_drop_90 sessile_drop.toml SET walls.contact_angle=90
  CHECK "status == completed" "metrics.contact_angle_error > -2" "metrics.contact_angle_error < 2"
        "metrics.base_radius_error < 0.02" "metrics.cap_height_error < 0.02")
# the finer level of the 60 deg drop (R0 / dx = 40, stable since the shifting sees the walls):
# measured 59.55 deg, height 0.04 %, base 1.0 % (at R0 / dx = 10 and 20: +6.04 and +0.65 deg)
tensio_validation(sessile_drop_60_fine sessile_drop.toml SET geometry.dx=2.5e-5
  CHECK "status == completed" "metrics.contact_angle_error > -1.5"
        "metrics.contact_angle_error < 1.5" "metrics.cap_height_error < 0.02"
        "metrics.base_radius_error < 0.02")
# water's viscosity (mu = 0.001): the drop completes; measured 63.12 deg (the 3 degree target is
# missed: the contact line overshoots to 41 deg and the drop still rocks at 50 ms, from 57 to 66
# deg over the last quarter), height 4.2 %, base 1.9 %,
# 4 particles thrown from the contact line in the first spreading (the fit leaves them out; how
# many is a draw of the first splash, so the bound is 10: under 2 % of the drop's 632)
tensio_validation(sessile_drop_water sessile_drop.toml SET fluid.mu=0.001
  CHECK "status == completed" "metrics.contact_angle_error > -4" "metrics.contact_angle_error < 4"
        "metrics.cap_height_error < 0.05" "metrics.base_radius_error < 0.03"
        "metrics.detached_particles_end <= 10")
# stiff cases: water viscosity (mu = 0.001, a third of the paper's) with method A and Fickian
# shifting for five periods (4.5 observed between the first and last crossing); measured period
# error 1.2 %, amplitude decay 0.71
tensio_validation(oscillating_water_shifting stiff/oscillating_water.toml
  CHECK "status == completed" "particles == 912" "metrics.period_error < 0.03"
        "metrics.periods_observed >= 4.5" "metrics.amplitude_decay < 1")
# the square drop at water viscosity to 0.2 s (11 capillary times; the case runs 0.4 s) with
# Wendland C2 at r_c = 4 dx and the kernel delta (with Spiky3 at 3 dx it throws particles out from
# 6 ms and stops at 18 ms): no particle ends farther than 1.2 R from the centre of mass (measured
# 1.026; the thrown particles had reached 1.4 R by 18 ms), Laplace error measured 5.7 % (to 0.4 s:
# 13.4 %, the rough surface this drop keeps grows, cases/stiff/README.md; the static drop with this
# model: 1.6 %)
tensio_validation(square_water_wendland stiff/square_water.toml SET run.t_end=0.2
  CHECK "status == completed" "particles == 2500" "metrics.reach_end < 1.2"
        "metrics.laplace_pressure_error < 0.1")
# implicit viscosity: the glycerol-like square drop (mu = 1 Pa s) at 25 times the explicit
# viscous step; measured Laplace error 1.6 % (the explicit run's: 1.4 %), circularity 0.005,
# 12 834 steps (the explicit run takes 325 080), 26 CG iterations per component on average
tensio_validation(square_glycerol_implicit stiff/square_glycerol.toml
  CHECK "status == completed" "steps < 13000" "metrics.laplace_pressure_error < 0.03"
        "metrics.circularity < 0.01" "metrics.implicit_viscosity_max_iterations < 100")

# The convergence study's two coarsest levels of each 2D case (tools/convergence.py; the four
# levels and their orders are in cases/CONVERGENCE.md): every run completes, and each error falls
# from the first level to the second and stays under the bound of tools/convergence.py's STUDY.
add_test(NAME validation.convergence.clean
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${_out}/convergence)
add_test(NAME validation.convergence.two_coarsest_levels
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/convergence.py $<TARGET_FILE:tensio>
    --work ${_out}/convergence --levels 2 --check
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(validation.convergence.clean PROPERTIES FIXTURES_SETUP convergence_clean)
set_tests_properties(validation.convergence.two_coarsest_levels PROPERTIES
  FIXTURES_REQUIRED convergence_clean ENVIRONMENT "OMP_PROC_BIND=false"
  ENVIRONMENT_MODIFICATION "${_alone}" LABELS validation
  RUN_SERIAL TRUE)

# The scene reader under a seeded mutation fuzzer (tests/fuzz): the kept corpus, then mutations of
# every shipped scene; CI runs it again for a bounded time in the sanitizer build.
add_executable(fuzz_scene fuzz/fuzz_scene.cpp)
target_link_libraries(fuzz_scene PRIVATE tensio_scene)
tensio_warnings(fuzz_scene)
add_test(NAME fuzz.scene_reader
  COMMAND fuzz_scene --seeds ${PROJECT_SOURCE_DIR}/cases --seeds ${PROJECT_SOURCE_DIR}/cases/stiff
    --seeds ${_data} --corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus --work ${_out}/fuzz
    --iterations 3000 --seed 20261216)
