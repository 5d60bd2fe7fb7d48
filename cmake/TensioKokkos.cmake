# Finds Kokkos (our bootstrap's build, or the user's Kokkos_ROOT) and checks that it has the
# backend this build asks for: Debian's binary Kokkos, for one, is Serial only.
find_package(Kokkos REQUIRED)
string(TOUPPER "${TENSIO_BACKEND}" _tensio_backend)
if(NOT _tensio_backend MATCHES "^(SERIAL|OPENMP|CUDA|HIP)$")
  message(FATAL_ERROR "TENSIO_BACKEND=${TENSIO_BACKEND}: expected SERIAL, OPENMP, CUDA or HIP")
endif()
if(NOT _tensio_backend IN_LIST Kokkos_DEVICES)
  message(FATAL_ERROR
    "The Kokkos found at ${Kokkos_DIR} has the backends '${Kokkos_DEVICES}', not ${_tensio_backend}. "
    "Use `make` (which builds a Kokkos with it into the cache) or pass Kokkos_ROOT of a Kokkos "
    "configured with Kokkos_ENABLE_${_tensio_backend}=ON.")
endif()
message(STATUS "Tensio: Kokkos ${Kokkos_VERSION} from ${Kokkos_DIR}, backends ${Kokkos_DEVICES}")
# Kokkos Kernels (sparse matrix, spmv, BLAS 1) for the implicit viscous solve; the bootstrap
# builds it beside its Kokkos, for the same backend.
find_package(KokkosKernels QUIET)
if(NOT KokkosKernels_FOUND)
  message(FATAL_ERROR
    "No Kokkos Kernels found beside the Kokkos at ${Kokkos_DIR}. Use `make` (which builds both "
    "into the cache) or pass KokkosKernels_ROOT of a Kokkos Kernels built on that Kokkos.")
endif()
message(STATUS "Tensio: Kokkos Kernels ${KokkosKernels_VERSION} from ${KokkosKernels_DIR}")
if(_tensio_backend STREQUAL "CUDA" AND TARGET CUDA::cudart)
  # The CUDA runtime linked statically, so that a binary built here runs on a machine with
  # another (or no) CUDA toolkit installed; only the driver library comes from the machine.
  get_target_property(_tensio_cudart CUDA::cudart IMPORTED_LOCATION)
  get_filename_component(_tensio_cuda_lib_dir "${_tensio_cudart}" DIRECTORY)
  find_library(TENSIO_CUDART_STATIC cudart_static HINTS "${_tensio_cuda_lib_dir}" REQUIRED)
  # (glibc 2.34 and later hold librt, libdl and libpthread, which the static runtime needs)
  set_target_properties(CUDA::cudart PROPERTIES IMPORTED_LOCATION "${TENSIO_CUDART_STATIC}")
endif()
# Kokkos 4's mdspan-based View miscompiled by GCC 12.2 to 12.4: a default-constructed View is
# not initialised, and assigning to it crashes (cmake/probes/kokkos_default_view.cpp). Refused
# here with its fixes rather than as a segmentation fault at run time.
if(Kokkos_VERSION VERSION_GREATER_EQUAL 4.5 AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND
   CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12.2 AND
   CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13 AND NOT CMAKE_CROSSCOMPILING)
  try_run(_tensio_view_run _tensio_view_built ${CMAKE_BINARY_DIR}/probes/kokkos_default_view
    ${CMAKE_CURRENT_LIST_DIR}/probes/kokkos_default_view.cpp
    LINK_LIBRARIES Kokkos::kokkos CXX_STANDARD 17 COMPILE_OUTPUT_VARIABLE _tensio_view_log)
  if(NOT _tensio_view_built)
    message(FATAL_ERROR "Tensio: the Kokkos probe did not compile:\n${_tensio_view_log}")
  endif()
  if(NOT _tensio_view_run STREQUAL "0")
    message(FATAL_ERROR
      "The Kokkos ${Kokkos_VERSION} at ${Kokkos_DIR}, compiled by GCC ${CMAKE_CXX_COMPILER_VERSION}, "
      "crashes when a default-constructed View is assigned (kokkos/kokkos#7464: GCC 12.2 to 12.4 "
      "skip the constexpr default constructor of SharedAllocationTracker in the mdspan-based View). "
      "Rebuild Kokkos with -DKokkos_ENABLE_IMPL_VIEW_LEGACY=ON, or use a Kokkos with "
      "kokkos/kokkos#8223, or another compiler.")
  endif()
  message(STATUS "Tensio: a default-constructed Kokkos View assigns safely (GCC 12 probe)")
endif()
