#pragma once
// The smoothing kernels a scene may name (kernel.name), with the support r_c / h of each: the one
// list that the kernels' shapes (smoothing_kernels.hpp), the scene schema and reader, and the
// dispatch to an instance (src/app/instance.hpp) read. Plain constants, no Kokkos: the scene
// library includes it too. src/CMakeLists.txt instantiates the solver for those of them that
// TENSIO_KERNELS names (cmake/TensioKernels.cmake, every one by default).
namespace tensio::smoothing {

struct KernelEntry {
  const char* name;
  double support; // r_c / h
};

inline constexpr KernelEntry kernel_table[] = {
    {"cubic_spline", 2.0}, {"wendland_c2", 2.0}, {"quintic_spline", 3.0}, {"spiky3", 3.0}};
inline constexpr int kernel_count = sizeof(kernel_table) / sizeof(kernel_table[0]);

} // namespace tensio::smoothing
