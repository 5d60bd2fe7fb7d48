#pragma once
// curvature = "surface_fit": the interface's curvature as the surface divergence of the normals,
// fitted over the surface particles only. At band particle i, in the frame of its normal nhat_i
// (tangential coordinates u (2D) or u, v (3D)), the tangential components of the surface
// particles' normals are fitted by weighted least squares (weights W_ij) as linear functions,
//   nhat_j . t1 = a1 + b1 u_j (+ c1 v_j),   nhat_j . t2 = a2 + b2 u_j + c2 v_j   (3D),
// over the surface particles j within r_c whose normal is within 60 degrees of nhat_i (the same
// side of the liquid, not a film's other face), i too when it is one. Their slopes are the
// curvature of the surface through the surface particles, kappa_s = b1 (2D), b1 + c2 (3D, the
// sum of the principal curvatures), positive for a convex drop; exact on a circle or a sphere.
// The interface lies half a spacing beyond the surface particles' centres (as curvature_at =
// "interface" takes it), so kappa_i = kappa_s / (1 + kappa_s (dx / 2) / (d - 1)), the parallel
// curve's (surface's). Eq. 18 sums the divergence over the band's one-sided support, the layers
// below included, and reads the surface layer's curvature first order high (1.017 (d - 1) / R at
// the interface of a disk at R/dx = 40 with exact normals); the fit over the surface particles
// has no inward bias. The positions enter only through u and v: the heights of a stepped surface
// (the Cartesian lattice's) do not enter the fit.
// Zero where the support holds no more surface particles than the fit's d unknowns, or too few
// spread along the surface (the normal equations' determinant below 1e-12 of their diagonal's
// product), or where |kappa_s| dx / (2 (d - 1)) >= 1/2, a feature the
// surface does not resolve.
#include "kernels/compat.hpp"
#include "kernels/matrix.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/parallel_curve.hpp"
#include "kernels/smoothing_kernels.hpp"

namespace tensio::curvature {

template <int Dim>
struct SurfaceFitFunctor {
  NeighborList neighbors;
  PairKernel pairs; // W_ij, the fit's weights
  double w_self;    // W(0), the weight of i itself
  VectorField<Dim> x;
  VectorField<Dim> nhat;
  IndexField surface;
  IndexField in_band;
  double dx;
  ScalarField kappa;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    kappa(i) = 0.0;
    if (in_band(i) == 0)
      return;
    const Vec<Dim> n_i = load<Dim>(nhat, i);
    // tangents: t1 = (-n_y, n_x) in 2D; in 3D t1 normal to n_i and to the axis least along it
    Vec<Dim> t1 = Vec<Dim>::zero(), t2 = Vec<Dim>::zero();
    if constexpr (Dim == 2) {
      t1[0] = -n_i[1];
      t1[1] = n_i[0];
    } else {
      int axis = 0;
      for (int d = 1; d < 3; ++d)
        if (compat::fabs(n_i[d]) < compat::fabs(n_i[axis]))
          axis = d;
      Vec<Dim> e = Vec<Dim>::zero();
      e[axis] = 1.0;
      t1 = e - dot(e, n_i) * n_i;
      t1 = (1.0 / norm(t1)) * t1;
      t2[0] = n_i[1] * t1[2] - n_i[2] * t1[1];
      t2[1] = n_i[2] * t1[0] - n_i[0] * t1[2];
      t2[2] = n_i[0] * t1[1] - n_i[1] * t1[0];
    }
    const double inv_dx = 1.0 / dx;
    // the normal equations of the fits, in the basis phi = (1, u) or (1, u, v)
    Mat<Dim> a = Mat<Dim>::zero();
    Vec<Dim> b1 = Vec<Dim>::zero(), b2 = Vec<Dim>::zero();
    int points = 0;
    // a surface particle j at r_j - r_i = d with normal n_j: its tangential coordinates in units
    // of dx (so that the normal equations' entries are of one order) against n_j . t1, n_j . t2
    const auto add = [&](const Vec<Dim>& d, const Vec<Dim>& n_j, double w) {
      Vec<Dim> phi;
      phi[0] = 1.0;
      phi[1] = dot(d, t1) * inv_dx;
      if constexpr (Dim == 3)
        phi[2] = dot(d, t2) * inv_dx;
      a.add_outer(w * phi, phi);
      b1 += (w * dot(n_j, t1)) * phi;
      if constexpr (Dim == 3)
        b2 += (w * dot(n_j, t2)) * phi;
      ++points;
    };
    if (surface(i) != 0)
      add(Vec<Dim>::zero(), n_i, w_self);
    const auto w_row = gather_row(pairs.w, i);
    for_each_flagged_neighbor(neighbors, x, surface, i, load<Dim>(x, i),
                              [&](const int k, const int j, const Vec<Dim>& rij) {
                                const Vec<Dim> n_j = load<Dim>(nhat, j);
                                // the same side of the liquid: not a film's other face
                                if (dot(n_j, n_i) > 0.5)
                                  add(-1.0 * rij, n_j, w_row(k)); // r_j - r_i
                              });
    if (points <= Dim)
      return;
    // too few spread along the surface: a determinant below 1e-12 of the diagonal's product
    double diagonal = 1.0;
    for (int d = 0; d < Dim; ++d)
      diagonal *= a.a[d][d];
    const double det = a.determinant();
    if (!(compat::fabs(det) > 1e-12 * diagonal))
      return;
    const Mat<Dim> inverse = a.inverse(det);
    // the surface divergence of the normals, d(n . t1)/du + d(n . t2)/dv, in units of 1 / dx
    double kappa_s = (inverse * b1)[1];
    if constexpr (Dim == 3)
      kappa_s += (inverse * b2)[2];
    kappa_s *= inv_dx;
    double moved;
    if (parallel_curvature<Dim>(kappa_s, 0.5 * dx, moved))
      kappa(i) = moved;
  }
};

template <int Dim, class Shape>
void surface_fit(const NeighborList& neighbors, const PairKernel& pairs,
                 const smoothing::Kernel<Shape, Dim>& kernel, const VectorField<Dim>& x,
                 const VectorField<Dim>& nhat, const IndexField& surface, const IndexField& in_band,
                 double dx, const ScalarField& kappa, int n) {
  require_pairs(neighbors, pairs.w, "tensio::curvature::surface_fit");
  Kokkos::parallel_for("tensio::curvature::surface_fit", each_particle(n),
                       SurfaceFitFunctor<Dim>{neighbors, pairs, kernel.value(0.0), x, nhat, surface,
                                              in_band, dx, kappa});
}

} // namespace tensio::curvature
