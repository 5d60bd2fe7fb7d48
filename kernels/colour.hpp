#pragma once
// The smoothed colour (the paper's eq. 5 with c^0 = 1 for every liquid particle):
//   c_i = sum_j V_j W_ij, the sum including j = i; c ~ 1 in the bulk, lower near the surface,
// with W_ij from the pairs' kernel (kernels/pair_kernel.hpp).
#include "kernels/neighbor_list.hpp"
#include "kernels/smoothing_kernels.hpp"

namespace tensio::colour {

template <int Dim, class Shape>
void smoothed_colour(const NeighborList& neighbors, const PairKernel& pairs,
                     const smoothing::Kernel<Shape, Dim>& kernel, const ScalarField& volume,
                     const ScalarField& c, int n) {
  require_pairs(neighbors, pairs.w, "tensio::colour::smoothed_colour");
  Kokkos::parallel_for(
      "tensio::colour::smoothed_colour", each_particle(n), KOKKOS_LAMBDA(const int i) {
        const auto volume_j = gather(volume);
        const double sum =
            sum_of_kernel_values(neighbors, pairs, i, [&](const int j, const double w_ij) {
              return volume_j(j) * w_ij;
            });
        c(i) = volume(i) * kernel.value(0.0) + sum;
      });
}

} // namespace tensio::colour
