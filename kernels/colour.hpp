#pragma once
// The smoothed colour (the paper's eq. 5 with c^0 = 1 for every liquid particle):
//   c_i = sum_j V_j W_ij, the sum including j = i; c ~ 1 in the bulk, lower near the surface.
#include "kernels/neighbor_list.hpp"
#include "kernels/smoothing_kernels.hpp"

namespace tensio::colour {

template <int Dim, class Shape>
void smoothed_colour(const NeighborList& neighbors, const smoothing::Kernel<Shape, Dim>& kernel,
                     const VectorField<Dim>& x, const ScalarField& volume, const ScalarField& c,
                     int n) {
  Kokkos::parallel_for(
      "tensio::colour::smoothed_colour", each_particle(n), KOKKOS_LAMBDA(const int i) {
        const auto volume_j = gather(volume);
        const Vec<1> sum = sum_over_row<1>(
            neighbors, gather(x), i, load<Dim>(x, i),
            [&](const int j, const Vec<Dim>&, const double r, const bool inside, Vec<1>& t) {
              const double term = volume_j(j) * kernel.value(r);
              t[0] = inside ? term : 0.0;
            });
        c(i) = volume(i) * kernel.value(0.0) + sum[0];
      });
}

} // namespace tensio::colour
