# The library (scene, plan, stepper, outputs) and the tensio program.
add_library(tensio_scene STATIC
  scene/schema.cpp
  scene/parse.cpp
  scene/reader.cpp
  scene/read_geometry.cpp
  scene/read_fluid.cpp
  scene/read_run.cpp
  scene/read_surface_tension.cpp
  scene/initial_state.cpp
  scene/resolved.cpp
  scene/sessile_shape.cpp
  core/plan.cpp
  core/budget.cpp
  app/prepare.cpp)
# kernels/*_table.hpp and the generated kernels/built_kernels.hpp (plain constants, no Kokkos) are
# the scene library's only includes from kernels/
target_include_directories(tensio_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}
                                               ${TENSIO_GENERATED_DIR})
target_link_libraries(tensio_scene PUBLIC tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
tensio_warnings(tensio_scene)
if(TENSIO_BACKEND STREQUAL "CUDA")
  # No device code in the scene library, and nvcc 11.8 cannot parse toml++'s generic lambdas:
  # Kokkos's nvcc_wrapper hands these files to the host compiler alone.
  target_compile_options(tensio_scene PRIVATE --host-only)
endif()

# Host-side maths of the references: least-squares fits and the viscous normal mode, with Eigen.
add_library(tensio_fits STATIC fits/fits.cpp fits/normal_mode.cpp)
target_include_directories(tensio_fits PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tensio_fits PRIVATE Eigen3::Eigen)
tensio_warnings(tensio_fits)
if(TENSIO_BACKEND STREQUAL "CUDA")
  target_compile_options(tensio_fits PRIVATE --host-only)
endif()

# The ranks of a run: the only code that includes mpi.h (no MPI reaches the kernels or a GPU
# compiler).
add_library(tensio_parallel STATIC parallel/ranks.cpp parallel/slabs.cpp)
target_include_directories(tensio_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tensio_parallel PRIVATE MPI::MPI_C)
# the C interface only: no deprecated C++ bindings from mpi.h
target_compile_definitions(tensio_parallel PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
tensio_warnings(tensio_parallel)
if(TENSIO_BACKEND STREQUAL "CUDA")
  target_compile_options(tensio_parallel PRIVATE --host-only)
endif()

# One file per (dimension, kernel) instance, so that they compile in parallel; the kernels are
# TENSIO_KERNELS' (cmake/TensioKernels.cmake).
set(_instances)
foreach(TENSIO_DIM 2 3)
  foreach(TENSIO_SHAPE IN LISTS TENSIO_KERNEL_SHAPES)
    set(_file ${CMAKE_CURRENT_BINARY_DIR}/instances/run_case_${TENSIO_DIM}d_${TENSIO_SHAPE}.cpp)
    configure_file(app/instantiate.cpp.in ${_file} @ONLY)
    list(APPEND _instances ${_file})
  endforeach()
endforeach()

add_library(tensio_core STATIC
  ${_instances}
  app/bench.cpp
  app/launch_counter.cpp
  app/dispatch.cpp
  app/outputs.cpp
  app/progress.cpp
  app/summary.cpp
  core/energy_budget.cpp
  core/host_fields.cpp
  core/metrics.cpp
  references/connected_body.cpp
  references/dam_break.cpp
  references/free_fall.cpp
  references/laplace.cpp
  references/oscillation.cpp
  references/puddle.cpp
  references/rayleigh_plateau.cpp
  references/reference.cpp
  references/sessile_drop.cpp
  references/static_disk.cpp
  core/stage_times.cpp
  io/checkpoint.cpp
  io/hdf5_file.cpp
  io/snapshots.cpp
  parallel/gather.cpp)
target_include_directories(tensio_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(tensio_core PUBLIC tensio_kernels tensio_scene tensio_fits tensio_parallel
                                         ${HDF5_C_LIBRARIES})
tensio_warnings(tensio_core)

add_executable(tensio app/main.cpp)
target_link_libraries(tensio PRIVATE tensio_core CLI11::CLI11)
tensio_warnings(tensio)
