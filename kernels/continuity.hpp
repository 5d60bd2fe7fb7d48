#pragma once
// Density by integration (methods.md, "Fluid model"; the paper's eq. 1):
//   d rho_i / dt = rho_i sum_j V_j (v_i - v_j) . grad W_ij,   V_j = m_j / rho_j.
#include "kernels/cell_grid.hpp"
#include "kernels/smoothing_kernels.hpp"

namespace tensio::continuity {

template <int Dim, class Shape>
void density_rate(const CellGrid<Dim>& grid, const smoothing::Kernel<Shape, Dim>& kernel,
                  const VectorField<Dim>& x, const VectorField<Dim>& v, const ScalarField& m,
                  const ScalarField& rho, const ScalarField& drho, int n) {
  Kokkos::parallel_for(
      "tensio::continuity::density_rate", each_particle(n), KOKKOS_LAMBDA(const int i) {
        const Vec<Dim> xi = load<Dim>(x, i);
        const Vec<Dim> vi = load<Dim>(v, i);
        double sum = 0.0;
        for_each_neighbor(grid, x, i, xi, [&](const int j, const Vec<Dim>& rij, const double r) {
          const Vec<Dim> vij = vi - load<Dim>(v, j);
          sum += m(j) / rho(j) * dot(vij, kernel.gradient(rij, r));
        });
        drho(i) = rho(i) * sum;
      });
}

} // namespace tensio::continuity
