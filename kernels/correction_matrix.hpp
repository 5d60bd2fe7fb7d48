#pragma once
// The correction matrix of Bonet & Lok (methods.md, step 2; the paper's eqs. 9-10):
//   L_i = sum_j V_j grad W_ij (x) (r_j - r_i),   grad~W_ij = L_i^-1 grad W_ij,
// so that sum_j V_j (f_j - f_i) grad~W_ij is exact for a linear f at any particle. The inverse
// is stored; where |det L_i| < min_det (an isolated particle) it falls back to the identity and
// the particle is counted. It is computed where the normals are (where: near_surface, or the
// surface particles, kernels/normals.hpp; every particle where empty), the particles whose normal
// and curvature read it, and is the identity elsewhere.
#include "kernels/matrix.hpp"
#include "kernels/neighbor_list.hpp"

namespace tensio::correction {

template <int Dim>
int inverse_correction_matrix(const NeighborList& neighbors, const PairKernel& pairs,
                              const VectorField<Dim>& x, const ScalarField& volume,
                              const MatrixField<Dim>& inverse, double min_det,
                              const IndexField& where, int n) {
  require_pairs(neighbors, pairs.f, "tensio::correction::inverse_correction_matrix");
  int fallbacks = 0;
  Kokkos::parallel_reduce(
      "tensio::correction::inverse_correction_matrix", each_particle(n),
      KOKKOS_LAMBDA(const int i, int& count) {
        if (where.extent(0) > 0 && where(i) == 0) {
          store_matrix<Dim>(inverse, i, Mat<Dim>::identity());
          return;
        }
        // L is symmetric: -V_j F_ij r_ij (x) r_ij with grad W_ij = F_ij r_ij (F_ij zero beyond
        // r_c), so a pair adds its Dim (Dim + 1) / 2 distinct entries, row by row (one loop: GCC
        // does not vectorise the row over a triangular loop nest)
        constexpr int entries = Dim * (Dim + 1) / 2;
        const auto volume_j = gather(volume);
        const Vec<entries> upper = sum_over_pairs<entries>(
            neighbors, pairs, gather(x), i, load<Dim>(x, i),
            [&](const int j, const Vec<Dim>& rij, double, const double f_ij, Vec<entries>& t) {
              const double c = -volume_j(j) * f_ij;
              for (int e = 0; e < entries; ++e)
                t[e] = c * rij[upper_row<Dim>(e)] * rij[upper_column<Dim>(e)];
            });
        Mat<Dim> L;
        for (int e = 0; e < entries; ++e) {
          L.a[upper_row<Dim>(e)][upper_column<Dim>(e)] = upper[e];
          L.a[upper_column<Dim>(e)][upper_row<Dim>(e)] = upper[e];
        }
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
