cmake_minimum_required(VERSION 3.22)
project(tensio VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(TENSIO_BACKEND "OPENMP" CACHE STRING "Kokkos backend this build requires: SERIAL, OPENMP, CUDA or HIP")
option(TENSIO_WERROR "Treat compiler warnings as errors" OFF)
option(TENSIO_BUILD_TESTS "Build the tests" ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(TensioKokkos)
include(TensioWarnings)
include(TensioKernels)

find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Runs on several processes (src/parallel): Debian's Open MPI, its C interface only.
find_package(MPI REQUIRED COMPONENTS C)

# The compute stages: header-only templates on dimension and smoothing kernel.
add_library(tensio_kernels INTERFACE)
target_include_directories(tensio_kernels INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(tensio_kernels INTERFACE Kokkos::kokkos Kokkos::kokkoskernels)
include(TensioHostVector)

add_subdirectory(src)
if(TENSIO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
