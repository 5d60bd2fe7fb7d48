#pragma once
// curvature = "surface_fit": the interface's curvature from the surface particles' positions,
// not from a divergence of the normals. At band particle i, in the frame of its normal nhat_i
// (tangential coordinates u (2D) or u, v (3D), height h along nhat_i), a quadratic height
//   h = c0 + c1 u + c2 u^2 / 2                                        (2D)
//   h = c0 + c1 u + c2 v + (c3 u^2 + 2 c4 u v + c5 v^2) / 2           (3D)
// is fitted by weighted least squares (weights W(|r_j - r_i|)) to the surface particles j within
// r_c, i too when it is one. The curve's curvature at its foot,
//   kappa_s = -c2 / (1 + c1^2)^(3/2)                                              (2D)
//   kappa_s = -((1 + c2^2) c3 - 2 c1 c2 c4 + (1 + c1^2) c5) / (1 + c1^2 + c2^2)^(3/2)  (3D, the
//             sum of the principal curvatures),
// positive for a convex drop, is that of the surface through the outermost particles' centres;
// the interface lies half a spacing beyond (as curvature_at = "interface" takes it), so kappa_i =
// kappa_s / (1 + kappa_s (dx / 2) / (d - 1)), the parallel curve's (surface's). The fit is
// second-order accurate for a smooth surface, where the divergence of the normals over the
// band's one-sided support is first order (eq. 18 reads 1.036 (d - 1) / R on the surface layer of
// a disk at R/dx = 34, whose own curvature is 1.015 (d - 1) / R). Zero where fewer surface
// particles than unknowns, or too few spread along the surface, are in the support (a pivot of
// the normal equations below 1e-12 of the largest diagonal), or where |kappa_s| dx / (2 (d - 1))
// >= 1/2, a feature the surface does not resolve.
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
  static constexpr int unknowns = Dim == 2 ? 3 : 6;
  NeighborList neighbors;
  smoothing::Kernel<Shape, Dim> kernel;
  VectorField<Dim> x;
  VectorField<Dim> nhat;
  IndexField surface;
  IndexField in_band;
  double dx;
  ScalarField kappa;

  // the basis of the height function at tangential coordinates (u, v)
  KOKKOS_INLINE_FUNCTION static void basis(double u, double v, double (&phi)[unknowns]) {
    phi[0] = 1.0;
    phi[1] = u;
    if constexpr (Dim == 2) {
      phi[2] = 0.5 * u * u;
    } else {
      phi[2] = v;
      phi[3] = 0.5 * u * u;
      phi[4] = u * v;
      phi[5] = 0.5 * v * v;
    }
  }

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
    double a[unknowns][unknowns] = {}, b[unknowns] = {};
    int points = 0;
    const auto add = [&](const Vec<Dim>& d, double w) {
      double phi[unknowns];
      // in units of dx, so that the normal equations' entries are of one order
      basis(dot(d, t1) * inv_dx, Dim == 3 ? dot(d, t2) * inv_dx : 0.0, phi);
      const double h = dot(d, n_i) * inv_dx;
      for (int p = 0; p < unknowns; ++p) {
        b[p] += w * phi[p] * h;
        for (int q = 0; q < unknowns; ++q)
          a[p][q] += w * phi[p] * phi[q];
      }
      ++points;
    };
    if (surface(i) != 0)
      add(Vec<Dim>::zero(), kernel.value(0.0));
    for_each_flagged_neighbor(neighbors, x, surface, i, load<Dim>(x, i),
                              [&](int, int, const Vec<Dim>& rij) {
                                add(-1.0 * rij, kernel.value(norm(rij))); // r_j - r_i
                              });
    if (points < unknowns || !solve_small<unknowns>(a, b, 1e-12))
      return;
    // the slopes c1, c2 are dimensionless; the second derivatives come in units of 1 / dx
    double kappa_s;
    if constexpr (Dim == 2) {
      const double slope = 1.0 + b[1] * b[1];
      kappa_s = -b[2] * inv_dx / (slope * compat::sqrt(slope));
    } else {
      const double slope = 1.0 + b[1] * b[1] + b[2] * b[2];
      kappa_s =
          -((1.0 + b[2] * b[2]) * b[3] - 2.0 * b[1] * b[2] * b[4] + (1.0 + b[1] * b[1]) * b[5]) *
          inv_dx / (slope * compat::sqrt(slope));
    }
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
