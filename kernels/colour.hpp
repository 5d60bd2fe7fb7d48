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
        double sum = volume(i) * kernel.value(0.0);
        for_each_neighbor(neighbors, x, i, load<Dim>(x, i),
                          [&](const int j, const Vec<Dim>&, const double r) {
                            sum += volume(j) * kernel.value(r);
                          });
        c(i) = sum;
      });
}

} // namespace tensio::colour
