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
// (the Cartesian lattice's) do not enter the fit. Zero where the support holds no more surface
// particles than unknowns, or too few spread along the surface (a pivot of the normal equations
// below 1e-12 of the largest diagonal), or where |kappa_s| dx / (2 (d - 1)) >= 1/2, a feature the
// surface does not resolve.
#include "kernels/compat.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/smoothing_kernels.hpp"

namespace tensio::curvature {

// Solves the symmetric N x N system a c = b in place by Gaussian elimination with partial
// pivoting; false where a pivot is below tiny times the largest diagonal entry.
template <int N>
KOKKOS_INLINE_FUNCTION bool solve_small(double (&a)[N][N], double (&b)[N], double tiny) {
  double scale = 0.0;
  for (int k = 0; k < N; ++k)
    scale = a[k][k] > scale ? a[k][k] : scale;
  if (!(scale > 0.0))
    return false;
  for (int col = 0; col < N; ++col) {
    int pivot = col;
    for (int row = col + 1; row < N; ++row)
      if (compat::fabs(a[row][col]) > compat::fabs(a[pivot][col]))
        pivot = row;
    if (!(compat::fabs(a[pivot][col]) > tiny * scale))
      return false;
    if (pivot != col) {
      for (int k = 0; k < N; ++k) {
        const double t = a[col][k];
        a[col][k] = a[pivot][k];
        a[pivot][k] = t;
      }
      const double t = b[col];
      b[col] = b[pivot];
      b[pivot] = t;
    }
    for (int row = col + 1; row < N; ++row) {
      const double f = a[row][col] / a[col][col];
      for (int k = col; k < N; ++k)
        a[row][k] -= f * a[col][k];
      b[row] -= f * b[col];
    }
  }
  for (int row = N - 1; row >= 0; --row) {
    double s = b[row];
    for (int k = row + 1; k < N; ++k)
      s -= a[row][k] * b[k];
    b[row] = s / a[row][row];
  }
  return true;
}

template <int Dim, class Shape>
struct SurfaceFitFunctor {
  static constexpr int unknowns = Dim; // 1, u (2D); 1, u, v (3D)
  NeighborList neighbors;
  smoothing::Kernel<Shape, Dim> kernel;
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
    double a[unknowns][unknowns] = {}, b1[unknowns] = {}, b2[unknowns] = {};
    int points = 0;
    // a surface particle j at r_j - r_i = d with normal n_j: its tangential coordinates in units
    // of dx (so that the normal equations' entries are of one order) against n_j . t1, n_j . t2
    const auto add = [&](const Vec<Dim>& d, const Vec<Dim>& n_j, double w) {
      double phi[unknowns];
      phi[0] = 1.0;
      phi[1] = dot(d, t1) * inv_dx;
      if constexpr (Dim == 3)
        phi[2] = dot(d, t2) * inv_dx;
      const double y1 = dot(n_j, t1), y2 = Dim == 3 ? dot(n_j, t2) : 0.0;
      for (int p = 0; p < unknowns; ++p) {
        b1[p] += w * phi[p] * y1;
        b2[p] += w * phi[p] * y2;
        for (int q = 0; q < unknowns; ++q)
          a[p][q] += w * phi[p] * phi[q];
      }
      ++points;
    };
    if (surface(i) != 0)
      add(Vec<Dim>::zero(), n_i, kernel.value(0.0));
    for_each_flagged_neighbor(neighbors, x, surface, i, load<Dim>(x, i),
                              [&](int, const int j, const Vec<Dim>& rij) {
                                const Vec<Dim> n_j = load<Dim>(nhat, j);
                                // the same side of the liquid: not a film's other face
                                if (dot(n_j, n_i) > 0.5)
                                  add(-1.0 * rij, n_j, kernel.value(norm(rij))); // r_j - r_i
                              });
    if (points <= unknowns)
      return;
    double a2[unknowns][unknowns];
    for (int p = 0; p < unknowns; ++p)
      for (int q = 0; q < unknowns; ++q)
        a2[p][q] = a[p][q];
    if (!solve_small<unknowns>(a, b1, 1e-12))
      return;
    // the surface divergence of the normals, d(n . t1)/du + d(n . t2)/dv, in units of 1 / dx
    double kappa_s = b1[1];
    if constexpr (Dim == 3) {
      if (!solve_small<unknowns>(a2, b2, 1e-12))
        return;
      kappa_s += b2[2];
    }
    kappa_s *= inv_dx;
    const double shift = kappa_s * 0.5 * dx / (Dim - 1);
    if (compat::fabs(shift) < 0.5)
      kappa(i) = kappa_s / (1.0 + shift);
  }
};

template <int Dim, class Shape>
void surface_fit(const NeighborList& neighbors, const smoothing::Kernel<Shape, Dim>& kernel,
                 const VectorField<Dim>& x, const VectorField<Dim>& nhat, const IndexField& surface,
                 const IndexField& in_band, double dx, const ScalarField& kappa, int n) {
  Kokkos::parallel_for(
      "tensio::curvature::surface_fit", each_particle(n),
      SurfaceFitFunctor<Dim, Shape>{neighbors, kernel, x, nhat, surface, in_band, dx, kappa});
}

} // namespace tensio::curvature
