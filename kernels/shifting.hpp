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
// the particle has no reliable normal, so no particle is pushed through the surface (the normals
// are those of the last force evaluation, computed within r_c of a surface particle only: a
// particle that has come within r_c of one since has none, and waits a step). |dr_i| is
// capped at max_shift (a guard against a step that would reorder neighbours). Positions only:
// the velocity is not corrected for the shift.
// With walls, the wall particles count in the sum with their volume m_w / rho_w, as they count
// as liquid in the colour and the detection: the wall completes the support of the liquid on
// it, so a particle at a wall is not pushed into it (without them the one-sided sum points away
// from the wall and the shift drives the first layer through it).
#include "kernels/neighbor_list.hpp"
#include "kernels/smoothing_kernels.hpp"
#include "kernels/walls.hpp"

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
  double scale;              // A h dt: D_i = scale |v_i|
  double w_dx;               // W(dx)
  double max_shift;          // cap on |dr_i|
  walls::WallSet<Dim> walls; // n = 0: no walls

  // [1 + R (W_ij / W(dx))^4] grad_i W_ij V_j, Sun et al. 2017 eq. 27
  KOKKOS_INLINE_FUNCTION Vec<Dim> term(const double volume_j, const Vec<Dim>& rij,
                                       const double r) const {
    const double ratio = kernel.value(r) / w_dx;
    const double tensile = 1.0 + 0.2 * ratio * ratio * ratio * ratio;
    return (tensile * volume_j) * kernel.gradient(rij, r);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    Vec<Dim> sum = Vec<Dim>::zero();
    bool near_surface = surface(i) != 0;
    const Vec<Dim> xi = load<Dim>(x, i);
    for_each_neighbor(neighbors, x, i, xi, [&](const int j, const Vec<Dim>& rij, double r) {
      sum += term(volume(j), rij, r);
      near_surface = near_surface || surface(j) != 0;
    });
    if (walls.n > 0)
      for_each_neighbor(walls.wall_neighbors, walls.x, i, xi,
                        [&](const int k, const Vec<Dim>& rik, double r) {
                          sum += term(walls.mass / walls.rho(k), rik, r);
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
                     double dx, double max_shift, const walls::WallSet<Dim>& walls, int n) {
  const Displacement<Dim, Shape> displacement{neighbors, kernel,           x,         v,
                                              volume,    surface,          nhat,      shift,
                                              scale,     kernel.value(dx), max_shift, walls};
  Kokkos::parallel_for("tensio::shifting::displacement", each_particle(n), displacement);
  Kokkos::parallel_for(
      "tensio::shifting::move", each_particle(n), KOKKOS_LAMBDA(const int i) {
        for (int d = 0; d < Dim; ++d)
          x(i, d) += shift(i, d);
      });
}

} // namespace tensio::shifting
