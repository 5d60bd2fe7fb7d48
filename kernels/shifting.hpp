#pragma once
// Fickian particle shifting for free-surface flows: the diffusion coefficient of Lind et al.
// 2012 (dr_i = -D grad C_i, D = A h |v_i| dt), the concentration gradient with the tensile
// term of Sun et al. 2017 (delta+-SPH, their eq. 27) and their free-surface treatment:
//   dr_i = -A h |v_i| dt sum_j [1 + R (W_ij / W(dx))^4] grad_i W_ij V_j,   R = 0.2.
// D grows with the particle's own advection |v_i| dt, so a liquid at rest is never shifted and
// a shift stays a fraction of a step's motion. (Sun's dt-free D = C Ma (2h)^2 was measured here
// to eject surface particles of the oscillating drop: see cases/stiff/README.md.)
// Full shifting in the bulk; on and near the free surface (a surface particle, or one with a
// surface neighbour within r_c) only the tangential part (I - nhat nhat) dr_i, and none where
// the particle has no reliable normal, so no particle is pushed through the surface. |dr_i| is
// capped at max_shift (a guard against a step that would reorder neighbours). Positions only:
// the velocity is not corrected for the shift.
#include "kernels/neighbor_list.hpp"
#include "kernels/smoothing_kernels.hpp"

namespace tensio::shifting {

template <int Dim, class Shape>
struct Displacement {
  NeighborList neighbors;
  smoothing::Kernel<Shape, Dim> kernel;
  VectorField<Dim> x, v;
  ScalarField volume;
  IndexField surface;
  VectorField<Dim> nhat;
  VectorField<Dim> shift;
  double scale;     // A h dt: D_i = scale |v_i|
  double w_dx;      // W(dx)
  double max_shift; // cap on |dr_i|

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    Vec<Dim> sum = Vec<Dim>::zero();
    bool near_surface = surface(i) != 0;
    for_each_neighbor(neighbors, x, i, load<Dim>(x, i),
                      [&](const int j, const Vec<Dim>& rij, double r) {
                        const double ratio = kernel.value(r) / w_dx;
                        const double tensile = 1.0 + 0.2 * ratio * ratio * ratio * ratio;
                        sum += (tensile * volume(j)) * kernel.gradient(rij, r);
                        near_surface = near_surface || surface(j) != 0;
                      });
    Vec<Dim> dr = (-scale * norm(load<Dim>(v, i))) * sum;
    if (near_surface) {
      const Vec<Dim> n = load<Dim>(nhat, i); // zero: no reliable normal, no shift
      dr = dot(n, n) == 0.0 ? Vec<Dim>::zero() : dr - dot(dr, n) * n;
    }
    const double length = norm(dr);
    if (length > max_shift)
      dr = (max_shift / length) * dr;
    store<Dim>(shift, i, dr);
  }
};

// Computes every particle's shift (a gather on the current positions), then moves them.
template <int Dim, class Shape>
void shift_particles(const NeighborList& neighbors, const smoothing::Kernel<Shape, Dim>& kernel,
                     const VectorField<Dim>& x, const VectorField<Dim>& v,
                     const ScalarField& volume, const IndexField& surface,
                     const VectorField<Dim>& nhat, const VectorField<Dim>& shift, double scale,
                     double dx, double max_shift, int n) {
  const Displacement<Dim, Shape> displacement{
      neighbors, kernel, x, v, volume, surface, nhat, shift, scale, kernel.value(dx), max_shift};
  Kokkos::parallel_for("tensio::shifting::displacement", each_particle(n), displacement);
  Kokkos::parallel_for(
      "tensio::shifting::move", each_particle(n), KOKKOS_LAMBDA(const int i) {
        for (int d = 0; d < Dim; ++d)
          x(i, d) += shift(i, d);
      });
}

} // namespace tensio::shifting
