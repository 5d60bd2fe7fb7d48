#pragma once
// The correction matrix of Bonet & Lok (methods.md, step 2; the paper's eqs. 9-10):
//   L_i = sum_j V_j grad W_ij (x) (r_j - r_i),   grad~W_ij = L_i^-1 grad W_ij,
// so that sum_j V_j (f_j - f_i) grad~W_ij is exact for a linear f at any particle. The inverse
// is stored; where |det L_i| < min_det (an isolated particle) it falls back to the identity and
// the particle is counted.
#include "kernels/matrix.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/smoothing_kernels.hpp"

namespace tensio::correction {

template <int Dim, class Shape>
int inverse_correction_matrix(const NeighborList& neighbors,
                              const smoothing::Kernel<Shape, Dim>& kernel,
                              const VectorField<Dim>& x, const ScalarField& volume,
                              const MatrixField<Dim>& inverse, double min_det, int n) {
  int fallbacks = 0;
  Kokkos::parallel_reduce(
      "tensio::correction::inverse_correction_matrix", each_particle(n),
      KOKKOS_LAMBDA(const int i, int& count) {
        Mat<Dim> L = Mat<Dim>::zero();
        for_each_neighbor(neighbors, x, i, load<Dim>(x, i),
                          [&](const int j, const Vec<Dim>& rij, const double r) {
                            L.add_outer(volume(j) * kernel.gradient(rij, r), -1.0 * rij);
                          });
        const double det = L.determinant();
        if (compat::fabs(det) < min_det) {
          store_matrix<Dim>(inverse, i, Mat<Dim>::identity());
          ++count;
        } else {
          store_matrix<Dim>(inverse, i, L.inverse(det));
        }
      },
      fallbacks);
  return fallbacks;
}

} // namespace tensio::correction
