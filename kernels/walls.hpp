#pragma once
// Solid walls by the generalised wall boundary condition of Adami, Hu & Adams (2012): layers of
// fixed dummy particles whose pressure and velocity are extrapolated from the liquid every step.
// With r_wf = r_w - r_f and W_wf = W(|r_wf|):
//   p_w   = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf      (eq. 27)
//   rho_w = rho0 (1 + gamma p_w / (rho0 c0^2))^(1/gamma)                       (inverse Tait)
//   v_w   = 2 v_wall - v~,  v~ = sum_f v_f W_wf / sum_f W_wf   (no slip, in the viscous term)
//   v_w*  = v~ - 2 (v~ . n_w) n_w                  (the mirror image, in the continuity equation)
// v_w* is extrapolated where the continuity equation reads it, from the same velocities (the
// half-step's); p_w, rho_w and v_w where the momentum equation does. The continuity equation's
// rho_w comes from the last force evaluation, whose inputs (positions, pressures, densities) a
// checkpoint holds, so a restart's setup recomputes it exactly and the restart is bitwise. The
// walls are at rest (v_wall = a_w =
// 0); n_w is the wall's unit normal into the liquid. A wall particle without liquid neighbours
// keeps p = 0, rho = rho0, v = v* = 0. The liquid then sees the wall particles as neighbours in the
// continuity equation (with v_w*, see continuity()), the momentum equation (with p_w, rho_w and the
// no-slip v_w), the colour, the detection and the shifting.
#include "kernels/neighbor_list.hpp"
#include "kernels/pair_terms.hpp"
#include "kernels/smoothing_kernels.hpp"

namespace tensio::walls {

// The wall particles (sorted by cell once: they do not move) and the lists between them and the
// liquid, which the binning stage rebuilds as the liquid moves.
template <int Dim>
struct WallSet {
  NeighborList wall_neighbors;   // for each liquid particle, the wall particles within r_c
  NeighborList liquid_neighbors; // for each wall particle, the liquid particles within r_c
  VectorField<Dim> x;
  IndexField id;      // the wall particle's place in the scene's list: the order of the lists' rows
  VectorField<Dim> v; // extrapolated no-slip velocity
  VectorField<Dim> mirror; // extrapolated velocity with its normal component mirrored
  VectorField<Dim> normal; // unit normal into the liquid
  ScalarField p, rho;
  double mass = 0.0; // rho0 dx^d, the same for every wall particle
  int n = 0;
};

template <int Dim, class Shape>
void extrapolate(const WallSet<Dim>& w, const smoothing::Kernel<Shape, Dim>& kernel,
                 const VectorField<Dim>& x, const VectorField<Dim>& v, const ScalarField& rho,
                 const ScalarField& p, const Vec<Dim>& gravity, double rho0, double c0,
                 double gamma) {
  const auto liquid = w.liquid_neighbors;
  const auto wx = w.x;
  const auto wv = w.v;
  const auto wp = w.p;
  const auto wrho = w.rho;
  const double stiffness = rho0 * c0 * c0 / gamma;
  Kokkos::parallel_for(
      "tensio::walls::extrapolate", each_particle(w.n), KOKKOS_LAMBDA(const int k) {
        double weight = 0.0, pressure = 0.0, hydrostatic = 0.0;
        Vec<Dim> velocity = Vec<Dim>::zero();
        for_each_neighbor(liquid, x, k, load<Dim>(wx, k),
                          [&](const int f, const Vec<Dim>& r_wf, const double r) {
                            const double W = kernel.value(r);
                            weight += W;
                            pressure += p(f) * W;
                            hydrostatic += rho(f) * dot(gravity, r_wf) * W;
                            velocity += W * load<Dim>(v, f);
                          });
        if (weight > 0.0) {
          const double p_w = (pressure + hydrostatic) / weight;
          const double ratio = 1.0 + p_w / stiffness;
          wp(k) = p_w;
          wrho(k) = rho0 * compat::pow(ratio > 1e-3 ? ratio : 1e-3, 1.0 / gamma);
          store<Dim>(wv, k, (-1.0 / weight) * velocity);
        } else {
          wp(k) = 0.0;
          wrho(k) = rho0;
          store<Dim>(wv, k, Vec<Dim>::zero());
        }
      });
}

// v_w* = v~ - 2 (v~ . n_w) n_w, v~ the Shepard average of the liquid's velocity (above).
template <int Dim, class Shape>
void mirror_velocity(const WallSet<Dim>& w, const smoothing::Kernel<Shape, Dim>& kernel,
                     const VectorField<Dim>& x, const VectorField<Dim>& v) {
  const auto liquid = w.liquid_neighbors;
  const auto wx = w.x;
  const auto wmirror = w.mirror;
  const auto wnormal = w.normal;
  Kokkos::parallel_for(
      "tensio::walls::mirror_velocity", each_particle(w.n), KOKKOS_LAMBDA(const int k) {
        double weight = 0.0;
        Vec<Dim> velocity = Vec<Dim>::zero();
        for_each_neighbor(liquid, x, k, load<Dim>(wx, k),
                          [&](const int f, const Vec<Dim>&, const double r) {
                            const double W = kernel.value(r);
                            weight += W;
                            velocity += W * load<Dim>(v, f);
                          });
        const Vec<Dim> average = weight > 0.0 ? (1.0 / weight) * velocity : Vec<Dim>::zero();
        const Vec<Dim> n_w = load<Dim>(wnormal, k);
        store<Dim>(wmirror, k, average - (2.0 * dot(average, n_w)) * n_w);
      });
}

// d rho_f / dt += rho_f sum_w V_w (v_f - v_w*) . grad W_fw with the mirrored velocity v_w*:
// liquid moving towards the wall meets the mirror of its normal motion, so its density, and then
// its pressure, rise and hold it off the wall also where a thin jet runs along the wall at a
// density below rho0 (with v_wall = 0 alone it drifts in); the tangential motion, unmirrored,
// adds no spurious expansion at the tip of such a jet (with the no-slip v_w it does).
template <int Dim, class Shape>
void continuity(const WallSet<Dim>& w, const smoothing::Kernel<Shape, Dim>& kernel,
                const VectorField<Dim>& x, const VectorField<Dim>& v, const ScalarField& rho,
                const ScalarField& drho, int n) {
  const auto walls = w.wall_neighbors;
  const auto wx = w.x;
  const auto wrho = w.rho;
  const auto wv = w.mirror;
  const double mass = w.mass;
  Kokkos::parallel_for(
      "tensio::walls::continuity", each_particle(n), KOKKOS_LAMBDA(const int i) {
        const Vec<Dim> vi = load<Dim>(v, i);
        double sum = 0.0;
        for_each_neighbor(walls, wx, i, load<Dim>(x, i),
                          [&](const int k, const Vec<Dim>& rij, const double r) {
                            sum += pair_terms::divergence(mass / wrho(k), vi - load<Dim>(wv, k),
                                                          kernel.gradient(rij, r));
                          });
        drho(i) += rho(i) * sum;
      });
}

// The wall particles' pressure and no-slip viscous terms of the momentum equation (the pair
// terms of kernels/pair_terms.hpp, with the wall's p_w, rho_w and v_w), added to a.
template <int Dim, class Shape>
void momentum(const WallSet<Dim>& w, const smoothing::Kernel<Shape, Dim>& kernel, double eta,
              const VectorField<Dim>& x, const VectorField<Dim>& v, const ScalarField& m,
              const ScalarField& volume, const ScalarField& rho, const ScalarField& p,
              const VectorField<Dim>& a, int n) {
  const auto walls = w.wall_neighbors;
  const auto wx = w.x;
  const auto wv = w.v;
  const auto wp = w.p;
  const auto wrho = w.rho;
  const double mass = w.mass;
  Kokkos::parallel_for(
      "tensio::walls::momentum", each_particle(n), KOKKOS_LAMBDA(const int i) {
        const Vec<Dim> vi = load<Dim>(v, i);
        const double rho_i = rho(i), p_i = p(i);
        const double volume_i = volume(i);
        Vec<Dim> force = Vec<Dim>::zero();
        for_each_neighbor(
            walls, wx, i, load<Dim>(x, i), [&](const int k, const Vec<Dim>& rij, const double r) {
              const double rho_k = wrho(k);
              const double volume_k = mass / rho_k;
              const double volumes = volume_i * volume_i + volume_k * volume_k;
              const double f_ij = kernel.derivative_over_r(r);
              force += pair_terms::pressure(volumes, rho_i, rho_k, p_i, wp(k), f_ij) * rij;
              force += pair_terms::viscous(volumes, eta, f_ij) * (vi - load<Dim>(wv, k));
            });
        for (int d = 0; d < Dim; ++d)
          a(i, d) += force[d] / m(i);
      });
}

// c_f += sum_w V_w W_fw: the wall counts as liquid, so that liquid on a wall is not surface.
template <int Dim, class Shape>
void colour(const WallSet<Dim>& w, const smoothing::Kernel<Shape, Dim>& kernel,
            const VectorField<Dim>& x, const ScalarField& c, int n) {
  const auto walls = w.wall_neighbors;
  const auto wx = w.x;
  const auto wrho = w.rho;
  const double mass = w.mass;
  Kokkos::parallel_for(
      "tensio::walls::colour", each_particle(n), KOKKOS_LAMBDA(const int i) {
        double sum = 0.0;
        for_each_neighbor(walls, wx, i, load<Dim>(x, i),
                          [&](const int k, const Vec<Dim>&, const double r) {
                            sum += mass / wrho(k) * kernel.value(r);
                          });
        c(i) += sum;
      });
}

} // namespace tensio::walls
