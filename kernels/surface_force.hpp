#pragma once
// The surface delta and the CSF force (methods.md, step 5; the paper's eqs. 4 and 20).
//   gradient    delta_i = lambda |n_i|                        (eq. 20; lambda = 3 in method A)
//   inverse_dx  delta_i = lambda / dx on surface particles    (Ehigiamusoe; methods B and C)
//   kernel      delta_i = lambda sum_{s in surface} dx^(d-1) W_is (a surface density spread over
//               the support; lambda = 1 integrates to one across a flat interface)
// Force per volume on band particles: f_s,i = -sigma kappa_i nhat_i delta_i, pointing into the
// liquid on a convex drop; it enters the momentum equation as f_s,i / rho_i.
#include "kernels/cell_grid.hpp"
#include "kernels/smoothing_kernels.hpp"

namespace tensio::surface_force {

enum class Delta { gradient, inverse_dx, kernel };

template <Delta D, int Dim, class Shape>
struct DeltaFunctor {
  CellGrid<Dim> grid;
  smoothing::Kernel<Shape, Dim> kernel;
  VectorField<Dim> x;
  VectorField<Dim> normal;
  IndexField surface;
  double lambda, dx;
  ScalarField delta;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    if constexpr (D == Delta::gradient) {
      delta(i) = lambda * norm(load<Dim>(normal, i));
    } else if constexpr (D == Delta::inverse_dx) {
      delta(i) = surface(i) != 0 ? lambda / dx : 0.0;
    } else {
      double area = dx;
      if constexpr (Dim == 3)
        area *= dx;
      double sum = surface(i) != 0 ? kernel.value(0.0) : 0.0;
      for_each_neighbor(grid, x, i, load<Dim>(x, i), [&](const int j, const Vec<Dim>&, double r) {
        if (surface(j) != 0)
          sum += kernel.value(r);
      });
      delta(i) = lambda * area * sum;
    }
  }
};

template <Delta D, int Dim, class Shape>
void surface_delta(const CellGrid<Dim>& grid, const smoothing::Kernel<Shape, Dim>& kernel,
                   const VectorField<Dim>& x, const VectorField<Dim>& normal,
                   const IndexField& surface, double lambda, double dx, const ScalarField& delta,
                   int n) {
  const char* labels[] = {"tensio::surface_delta::gradient", "tensio::surface_delta::inverse_dx",
                          "tensio::surface_delta::kernel"};
  Kokkos::parallel_for(
      labels[static_cast<int>(D)], each_particle(n),
      DeltaFunctor<D, Dim, Shape>{grid, kernel, x, normal, surface, lambda, dx, delta});
}

// a_i += f_s,i / rho_i on band particles.
template <int Dim>
void add_csf_acceleration(double sigma, const ScalarField& kappa, const VectorField<Dim>& nhat,
                          const ScalarField& delta, const IndexField& in_band,
                          const ScalarField& rho, const VectorField<Dim>& a, int n) {
  Kokkos::parallel_for(
      "tensio::surface_force::csf", each_particle(n), KOKKOS_LAMBDA(const int i) {
        if (in_band(i) == 0)
          return;
        const double scale = -sigma * kappa(i) * delta(i) / rho(i);
        for (int d = 0; d < Dim; ++d)
          a(i, d) += scale * nhat(i, d);
      });
}

} // namespace tensio::surface_force
