# TENSIO_KERNELS: the smoothing kernels (kernel.name) this build instantiates the solver for, in
# 2D and 3D. Every kernel by default. A GPU build of some of them compiles in a fraction of the
# time (each instance is minutes of nvcc or hipcc); a scene naming a kernel left out is refused
# when it is read. The tests run scenes on every kernel, so a restricted build has no tests.
# The names and their shapes (kernels/smoothing_kernels.hpp), in the order of
# kernels/kernel_table.hpp:
set(_tensio_kernel_names cubic_spline wendland_c2 quintic_spline spiky3)
set(_tensio_kernel_shapes CubicSpline WendlandC2 QuinticSpline Spiky3)
set(TENSIO_KERNELS "${_tensio_kernel_names}" CACHE STRING
    "Smoothing kernels to instantiate, a ;-list of: ${_tensio_kernel_names}")

foreach(_name IN LISTS TENSIO_KERNELS)
  if(NOT _name IN_LIST _tensio_kernel_names)
    message(FATAL_ERROR "TENSIO_KERNELS: no kernel ${_name}; the kernels are ${_tensio_kernel_names}")
  endif()
endforeach()
if(NOT TENSIO_KERNELS)
  message(FATAL_ERROR "TENSIO_KERNELS is empty; name one or more of ${_tensio_kernel_names}")
endif()

# TENSIO_KERNEL_SHAPES and _names_built: the shapes and names built, in the table's order, once
# each; _built: the C++ initialiser of kernel_built.
set(TENSIO_KERNEL_SHAPES)
set(_names_built)
set(_built)
set(_all_built TRUE)
foreach(_name _shape IN ZIP_LISTS _tensio_kernel_names _tensio_kernel_shapes)
  if(_name IN_LIST TENSIO_KERNELS)
    list(APPEND TENSIO_KERNEL_SHAPES ${_shape})
    list(APPEND _names_built ${_name})
    list(APPEND _built true)
  else()
    list(APPEND _built false)
    set(_all_built FALSE)
  endif()
endforeach()
if(NOT _all_built AND TENSIO_BUILD_TESTS)
  message(FATAL_ERROR "TENSIO_KERNELS=${TENSIO_KERNELS}: the tests run scenes on every kernel; "
                      "build them with every kernel, or a subset with -DTENSIO_BUILD_TESTS=OFF")
endif()
list(JOIN _built ", " TENSIO_KERNEL_BUILT)
list(JOIN _names_built ", " TENSIO_KERNEL_LIST)
set(TENSIO_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
configure_file(${PROJECT_SOURCE_DIR}/kernels/built_kernels.hpp.in
               ${TENSIO_GENERATED_DIR}/kernels/built_kernels.hpp @ONLY)
