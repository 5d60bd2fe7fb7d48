#pragma once
// Wetting: a static contact angle theta at the walls, by Brackbill, Kothe & Zemach's (1992) wall
// adhesion, as Breinlinger et al. (2013) use it in SPH, applied to the free-surface models here.
// Near a wall the outward unit normal of the interface turns to the one the angle prescribes,
//   nhat_wall = n_w cos(theta) + t_w sin(theta),                                   (BKZ eq. 43)
// with n_w the wall's unit normal into the liquid (of the nearest wall particle) and t_w the unit
// wall tangent pointing away from the liquid: the part of the particle's own nhat along the wall.
// The turn is blended over the support, so that the curvature that follows from the normals
// (kernels/curvature.hpp) bends the surface into the prescribed angle without a jump:
//   nhat_i <- normalise((1 - w_i) nhat_i + w_i nhat_wall),  w_i = 1 for d_i <= dx, falling
//   linearly to 0 at d_i = r_c, d_i the distance to the nearest wall particle
// (the first liquid layer lies dx from the first wall layer). |n_i|, which the gradient delta
// reads, is kept. Where nhat_i is within 3 degrees of +-n_w (|t| < 0.05) the tangent is not
// defined and the normal is kept: such a particle lies on a surface parallel to the wall.
// Young's balance at the contact line holds the wall-normal part of the surface force: the wall
// takes it (contact_force), so that the force does not press the drop into the wall or lift it,
// and only the tangential part moves the contact line.
#include "kernels/neighbor_list.hpp"
#include "kernels/walls.hpp"

namespace tensio::wetting {

struct ContactAngle {
  double cos_theta = 0.0, sin_theta = 1.0;
  double dx = 0.0, support_radius = 0.0;
};

// The blended normals above on band particles within r_c of a wall; wall_contact_i = w_i n_w
// (zero beyond r_c of every wall particle, and off the band).
template <int Dim>
void contact_normals(const walls::WallSet<Dim>& w, const ContactAngle& angle,
                     const VectorField<Dim>& x, const IndexField& in_band,
                     const VectorField<Dim>& normal, const VectorField<Dim>& nhat,
                     const VectorField<Dim>& wall_contact, int n) {
  const auto walls = w.wall_neighbors;
  const auto wx = w.x;
  const auto wnormal = w.normal;
  const ContactAngle a = angle;
  Kokkos::parallel_for(
      "tensio::wetting::contact_normals", each_particle(n), KOKKOS_LAMBDA(const int i) {
        store<Dim>(wall_contact, i, Vec<Dim>::zero());
        if (in_band(i) == 0)
          return;
        int nearest = -1;
        double distance = a.support_radius;
        for_each_neighbor(walls, wx, i, load<Dim>(x, i),
                          [&](const int k, const Vec<Dim>&, const double r) {
                            if (r < distance) {
                              distance = r;
                              nearest = k;
                            }
                          });
        if (nearest < 0)
          return;
        const double ramp = (a.support_radius - distance) / (a.support_radius - a.dx);
        const double weight = ramp > 1.0 ? 1.0 : ramp;
        const Vec<Dim> n_w = load<Dim>(wnormal, nearest);
        store<Dim>(wall_contact, i, weight * n_w);
        const Vec<Dim> own = load<Dim>(nhat, i);
        const Vec<Dim> along = own - dot(own, n_w) * n_w;
        const double length = norm(along);
        if (length < 0.05)
          return;
        const Vec<Dim> target = a.cos_theta * n_w + (a.sin_theta / length) * along;
        const Vec<Dim> blended = (1.0 - weight) * own + weight * target;
        const double blended_length = norm(blended);
        if (blended_length == 0.0)
          return;
        const Vec<Dim> turned = (1.0 / blended_length) * blended;
        store<Dim>(nhat, i, turned);
        store<Dim>(normal, i, -norm(load<Dim>(normal, i)) * turned);
      });
}

// a_i -= (f_i . n_w) n_w w_i on band particles near a wall, f_i = -sigma kappa_i delta_i nhat_i /
// rho_i the CSF acceleration (kernels/surface_force.hpp): the wall takes the force's wall-normal
// part, in full in the first layer and fading to none at r_c (wall_contact = w n_w).
template <int Dim>
void contact_force(double sigma, const VectorField<Dim>& wall_contact, const ScalarField& kappa,
                   const VectorField<Dim>& nhat, const ScalarField& delta,
                   const IndexField& in_band, const ScalarField& rho, const VectorField<Dim>& a,
                   int n) {
  Kokkos::parallel_for(
      "tensio::wetting::contact_force", each_particle(n), KOKKOS_LAMBDA(const int i) {
        const Vec<Dim> c = load<Dim>(wall_contact, i);
        const double weight = norm(c);
        if (in_band(i) == 0 || weight == 0.0)
          return;
        const Vec<Dim> f = (-sigma * kappa(i) * delta(i) / rho(i)) * load<Dim>(nhat, i);
        const Vec<Dim> taken = (dot(f, c) / weight) * c;
        for (int d = 0; d < Dim; ++d)
          a(i, d) -= taken[d];
      });
}

} // namespace tensio::wetting
