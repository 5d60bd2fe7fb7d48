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
//   sirotkin_band  eq. 18 with the correction matrix of the band's own neighbours,
//            L_band,i = sum_{j in band} V_j grad W_ij (x) (r_j - r_i): the divergence is exact for
//            a linear nhat over the set the sum runs on. Eq. 18's L_i is built over every
//            neighbour, so where the band ends inside the liquid (its innermost layer, whose inner
//            neighbours carry no normal) it reads kappa about 25 % low at every resolution (spiky3,
//            r_c = 3 dx); identity where |det L_band,i| < min_det, as in the correction stage.
// curvature_at_interface then moves a band particle's curvature to the interface along its
// normal: kappa_i / (1 + kappa_i s_i / (d - 1)), with s_i = dx / 2 + max over the surface
// particles j within r_c of nhat_i . (r_j - r_i), the depth of i below the interface (half a
// spacing beyond the outermost particles). On a disk or sphere the level set through i has
// curvature (d - 1) / r_i > (d - 1) / R, so the force of the band, a few spacings deep, is first
// order too strong without it. Left unchanged where |kappa_i| s_i / (d - 1) >= 1/2, a feature
// the band does not resolve.
#include "kernels/curvature_table.hpp"
#include "kernels/matrix.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/parallel_curve.hpp"
#include "kernels/smoothing_kernels.hpp"

namespace tensio::curvature {

template <Formula F, int Dim, class Shape>
struct CurvatureFunctor {
  NeighborList neighbors;
  PairKernel pairs; // F_ij, and W_ij for morris
  smoothing::Kernel<Shape, Dim> kernel;
  VectorField<Dim> x;
  ScalarField volume;
  VectorField<Dim> nhat;
  IndexField in_band;
  MatrixField<Dim> inverse; // sirotkin
  ScalarField kappa;
  double min_det; // sirotkin_band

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
    Mat<Dim> L_band = Mat<Dim>::zero(), dn_grad = Mat<Dim>::zero(); // sirotkin_band
    const auto f_row = gather_row(pairs.f, i);
    [[maybe_unused]] const auto w_row = gather_row(pairs.w, F == Formula::morris ? i : 0);
    for_each_flagged_neighbor(neighbors, x, in_band, i, load<Dim>(x, i),
                              [&](const int k, const int j, const Vec<Dim>& rij) {
                                const double volume_j = volume(j);
                                const Vec<Dim> grad = f_row(k) * rij; // grad W_ij = F_ij r_ij
                                const Vec<Dim> dn = load<Dim>(nhat, j) - n_i;
                                if constexpr (F == Formula::sirotkin) {
                                  numerator += volume_j * dot(dn, L_inv * grad);
                                } else if constexpr (F == Formula::sirotkin_band) {
                                  L_band.add_outer(volume_j * grad, -1.0 * rij);
                                  dn_grad.add_outer(volume_j * grad, dn);
                                } else {
                                  numerator += volume_j * dot(dn, grad);
                                  if constexpr (F == Formula::morris)
                                    denominator += volume_j * w_row(k);
                                  else
                                    denominator -=
                                        volume_j * dot(rij, grad); // (r_j - r_i) . grad W_ij
                                }
                              });
    if constexpr (F == Formula::sirotkin) {
      kappa(i) = numerator;
    } else if constexpr (F == Formula::sirotkin_band) {
      // sum_j V_j dn_j . L^-1 grad W_ij = trace(L^-1 sum_j V_j grad W_ij (x) dn_j)
      const double det = L_band.determinant();
      const Mat<Dim> inv = compat::fabs(det) < min_det ? Mat<Dim>::identity() : L_band.inverse(det);
      double trace = 0.0;
      for (int a = 0; a < Dim; ++a)
        for (int b = 0; b < Dim; ++b)
          trace += inv.a[a][b] * dn_grad.a[b][a];
      kappa(i) = trace;
    } else if constexpr (F == Formula::morris)
      kappa(i) = numerator / denominator;
    else
      kappa(i) = denominator != 0.0 ? Dim * numerator / denominator : 0.0;
  }
};

template <int Dim>
struct InterfaceCurvatureFunctor {
  NeighborList neighbors;
  VectorField<Dim> x;
  VectorField<Dim> nhat;
  IndexField surface;
  IndexField in_band;
  double dx;
  ScalarField kappa;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    if (in_band(i) == 0)
      return;
    const Vec<Dim> n_i = load<Dim>(nhat, i);
    double depth = 0.0; // i itself when it is a surface particle
    for_each_flagged_neighbor(neighbors, x, surface, i, load<Dim>(x, i),
                              [&](int, int, const Vec<Dim>& rij) {
                                const double along = -dot(n_i, rij); // nhat_i . (r_j - r_i)
                                if (along > depth)
                                  depth = along;
                              });
    double moved;
    if (parallel_curvature<Dim>(kappa(i), 0.5 * dx + depth, moved))
      kappa(i) = moved;
  }
};

template <Formula F, int Dim, class Shape>
void curvature(const NeighborList& neighbors, const PairKernel& pairs,
               const smoothing::Kernel<Shape, Dim>& kernel, const VectorField<Dim>& x,
               const ScalarField& volume, const VectorField<Dim>& nhat, const IndexField& in_band,
               const MatrixField<Dim>& inverse, const ScalarField& kappa, double min_det, int n) {
  const char* labels[] = {"tensio::curvature::morris", "tensio::curvature::sirotkin",
                          "tensio::curvature::adami", "tensio::curvature::sirotkin_band"};
  require_pairs(neighbors, pairs.f, labels[static_cast<int>(F)]);
  if (F == Formula::morris)
    require_pairs(neighbors, pairs.w, labels[static_cast<int>(F)]);
  Kokkos::parallel_for(labels[static_cast<int>(F)], each_particle(n),
                       CurvatureFunctor<F, Dim, Shape>{neighbors, pairs, kernel, x, volume, nhat,
                                                       in_band, inverse, kappa, min_det});
}

// kappa_i of the band moved to the interface (in place: each particle reads its own kappa only).
template <int Dim>
void curvature_at_interface(const NeighborList& neighbors, const VectorField<Dim>& x,
                            const VectorField<Dim>& nhat, const IndexField& surface,
                            const IndexField& in_band, double dx, const ScalarField& kappa, int n) {
  Kokkos::parallel_for(
      "tensio::curvature::at_interface", each_particle(n),
      InterfaceCurvatureFunctor<Dim>{neighbors, x, nhat, surface, in_band, dx, kappa});
}

} // namespace tensio::curvature
