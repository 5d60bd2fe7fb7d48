#pragma once
// Curvature from the outward unit normals (methods.md, step 4; the paper's eqs. 14-19), so that
// a convex drop has kappa = +(d-1)/R. Sums run over the neighbours j in the band (the particles
// with a reliable normal that carry the force); kappa is computed for band particles and is zero
// elsewhere. With grad W_ij = grad_i W_ij, sum_j V_j (f_j - f_i) grad W_ij approximates +grad f.
//   morris   kappa_i = sum_j V_j (nhat_j - nhat_i) . grad W_ij / sum_j V_j W_ij   (eq. 17,
//            the normalisation over the band, i included)
//   sirotkin kappa_i = sum_j V_j (nhat_j - nhat_i) . L_i^-1 grad W_ij            (eq. 18)
//   adami    kappa_i = d sum_j V_j (nhat_j - nhat_i) . grad W_ij
//                      / sum_j V_j (r_j - r_i) . grad W_ij                        (eq. 19, with
//            the denominator's sign of methods.md)
#include "kernels/cell_grid.hpp"
#include "kernels/matrix.hpp"
#include "kernels/smoothing_kernels.hpp"

namespace tensio::curvature {

enum class Formula { morris, sirotkin, adami };

template <Formula F, int Dim, class Shape>
struct CurvatureFunctor {
  CellGrid<Dim> grid;
  smoothing::Kernel<Shape, Dim> kernel;
  VectorField<Dim> x;
  ScalarField volume;
  VectorField<Dim> nhat;
  IndexField in_band;
  MatrixField<Dim> inverse; // sirotkin
  ScalarField kappa;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    if (in_band(i) == 0) {
      kappa(i) = 0.0;
      return;
    }
    const Vec<Dim> n_i = load<Dim>(nhat, i);
    Mat<Dim> L_inv = Mat<Dim>::identity();
    if constexpr (F == Formula::sirotkin)
      L_inv = load_matrix<Dim>(inverse, i);
    double numerator = 0.0;
    double denominator = F == Formula::morris ? volume(i) * kernel.value(0.0) : 0.0;
    for_each_neighbor(grid, x, i, load<Dim>(x, i), [&](const int j, const Vec<Dim>& rij, double r) {
      if (in_band(j) == 0)
        return;
      const double volume_j = volume(j);
      const Vec<Dim> grad = kernel.gradient(rij, r);
      const Vec<Dim> dn = load<Dim>(nhat, j) - n_i;
      if constexpr (F == Formula::sirotkin) {
        numerator += volume_j * dot(dn, L_inv * grad);
      } else {
        numerator += volume_j * dot(dn, grad);
        if constexpr (F == Formula::morris)
          denominator += volume_j * kernel.value(r);
        else
          denominator -= volume_j * dot(rij, grad); // (r_j - r_i) . grad W_ij
      }
    });
    if constexpr (F == Formula::sirotkin)
      kappa(i) = numerator;
    else if constexpr (F == Formula::morris)
      kappa(i) = numerator / denominator;
    else
      kappa(i) = denominator != 0.0 ? Dim * numerator / denominator : 0.0;
  }
};

template <Formula F, int Dim, class Shape>
void curvature(const CellGrid<Dim>& grid, const smoothing::Kernel<Shape, Dim>& kernel,
               const VectorField<Dim>& x, const ScalarField& volume, const VectorField<Dim>& nhat,
               const IndexField& in_band, const MatrixField<Dim>& inverse, const ScalarField& kappa,
               int n) {
  const char* labels[] = {"tensio::curvature::morris", "tensio::curvature::sirotkin",
                          "tensio::curvature::adami"};
  Kokkos::parallel_for(
      labels[static_cast<int>(F)], each_particle(n),
      CurvatureFunctor<F, Dim, Shape>{grid, kernel, x, volume, nhat, in_band, inverse, kappa});
}

} // namespace tensio::curvature
