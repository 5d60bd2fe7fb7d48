#pragma once
// The surface delta normalised on a flat free surface (surface_tension.normalise_delta).
// Across an interface the delta must integrate to one, int delta dn = 1, so that the CSF force
// per unit area is sigma kappa (the paper's eq. 4). On a free surface the colour gradient only
// sees the liquid side, so |n| integrates to well below one, and each method carries a lambda
// calibrated for one kernel and support (method A's 3 for spiky3 at 3 dx). Normalised, lambda is
// computed instead: the scene's own interface stages run with lambda = 1 on a slab of the
// Cartesian lattice, and a column of particles across its upper surface gives
//   lambda = 1 / (dx sum_{k in band} delta_k),
// the column's particles standing for dx^(d-1) of the surface each with volume dx^d. The value
// depends on the kernel, support, detection, normals, band and delta, and not on dx or the
// liquid.
// The css force is normalised on the same slab by what it transmits: the surface stress's pairs
// across the plane x = 0 under the upper surface must pull as hard as a pressure sigma per unit
// length pushes through the bulk lattice, where sum_j V_j r_ji (x) grad W_ij = M I (M = 1 / the
// scale of core/gradient_normalisation.hpp: 0.963 for spiky3 at 3 dx in 2D, 1 when the gradient
// is normalised), so that the pressure that balances the tension reads sigma / R:
//   lambda = M sigma L / sum_{i: x_i < 0, j: x_j > 0} F_ij,x,
// F_ij the pair force of kernels/surface_force.hpp at lambda = 1 and L the length of surface the
// summed particles stand for (1 in 2D, where forces are per unit depth; dx in 3D, one layer in
// z). Near a free surface a particle has no partners above it, so the stress carries less than
// sigma int delta dn: this rule, not the delta's integral, sets the tension of a flat surface.
#include "core/gradient_normalisation.hpp"
#include "core/simulation.hpp"
#include "scene/initial_state.hpp"

#include <cmath>
#include <stdexcept>

namespace tensio {

// A slab 2 half_width wide (in x and z) and 2 half_depth deep of the scene's liquid at rest,
// with every interface choice of the scene and lambda = 1.
inline Scene flat_surface_slab(const Scene& s) {
  Scene slab = s;
  const int reach = static_cast<int>(std::ceil(s.support_over_dx));
  const int half_width = 3 * reach + 2, half_depth = 2 * reach + 2;
  slab.shape = s.dimension == 2 ? "rectangle" : "box";
  slab.lattice = "cartesian";
  slab.initial_pressure = "zero";
  slab.center = Vec3{};
  slab.size = Vec3{2 * half_width * s.dx, 2 * half_depth * s.dx,
                   s.dimension == 3 ? 2 * half_width * s.dx : 0.0};
  slab.radius = slab.hole_radius = slab.perturbation = 0.0;
  for (int d = 0; d < 3; ++d) {
    slab.domain_min[d] = -0.5 * slab.size[d] - 2.0 * s.support_radius;
    slab.domain_max[d] = 0.5 * slab.size[d] + 2.0 * s.support_radius;
  }
  slab.velocity = "rest";
  slab.gravity = Vec3{};
  slab.walls = "none";
  slab.shifting = "none";
  slab.viscosity_integration = "explicit";
  slab.reference = "none";
  slab.integrate = true;
  slab.surface_tension.coefficient = 1.0;
  slab.surface_tension.normalise_delta = false;
  return slab;
}

// The css pair forces across x = 0 (in x) under the slab's upper surface, at lambda = 1.
template <int Dim, class Shape>
double tension_across_a_cut(const Scene& slab, Particles<Dim>& p, const StepFields<Dim>& fields) {
  const smoothing::Kernel<Shape, Dim> kernel = scene_kernel<Dim, Shape>(slab);
  const HostField x = to_host("x", p.x), nhat = to_host("nhat", fields.nhat);
  const HostField delta = to_host("delta", fields.delta);
  const HostField band = to_host("band", fields.band);
  const HostField m = to_host("m", p.m), rho = to_host("rho", p.rho);
  const auto at = [](const HostField& f, int i, int d) { return f.real[i * Dim + d]; };
  const auto nhat_of = [&](int k) {
    Vec<Dim> v;
    for (int d = 0; d < Dim; ++d)
      v[d] = at(nhat, k, d);
    return v;
  };
  const auto tension = [&](int k) { return band.integer[k] != 0 ? delta.real[k] : 0.0; };
  const double rc = slab.support_radius, dx = slab.dx, w_dx = kernel.value(dx);
  double force = 0.0;
  for (int i = 0; i < p.n; ++i) {
    const bool in_layer = Dim == 2 || (at(x, i, 2) > 0.0 && at(x, i, 2) < dx);
    if (!(at(x, i, 0) < 0.0 && at(x, i, 0) > -rc && at(x, i, 1) > 0.0 && in_layer))
      continue;
    const double volume_i = m.real[i] / rho.real[i];
    for (int j = 0; j < p.n; ++j) {
      if (!(at(x, j, 0) > 0.0))
        continue;
      Vec<Dim> rij;
      for (int d = 0; d < Dim; ++d)
        rij[d] = at(x, i, d) - at(x, j, d);
      const double r = norm(rij);
      if (!(r < rc) || (band.integer[i] == 0 && band.integer[j] == 0))
        continue;
      force += surface_force::css_pair(volume_i, tension(i), nhat_of(i), m.real[j] / rho.real[j],
                                       tension(j), nhat_of(j), kernel.gradient(rij, r),
                                       kernel.value(r) / w_dx,
                                       slab.surface_tension.artificial_stress)[0];
    }
  }
  return force;
}

template <int Dim, class Shape>
double flat_surface_lambda(const Scene& scene) {
  const Scene slab = flat_surface_slab(scene);
  const Plan plan = make_plan(slab);
  Simulation<Dim, Shape> sim(slab, plan, 1.0);
  sim.run_locally(); // every rank computes the whole slab, as one rank does
  sim.load(make_initial_state(slab));
  sim.run_setup();
  auto& p = sim.particles();
  if (scene.surface_tension.force == "css") {
    const double force = tension_across_a_cut<Dim, Shape>(slab, p, sim.fields());
    if (!(force > 0.0))
      throw std::runtime_error(scene.where("surface_tension.method") +
                               ": surface_tension.normalise_delta: the surface stress transmits "
                               "no tension across a flat surface with these interface choices");
    const double moment = 1.0 / lattice_gradient_scale(scene_kernel<Dim, Shape>(slab), slab.dx);
    return moment * (Dim == 2 ? 1.0 : scene.dx) / force;
  }
  const HostField x = to_host("x", p.x);
  const HostField delta = to_host("delta", sim.fields().delta);
  const HostField band = to_host("band", sim.fields().band);
  // the column through x = z = dx / 2, above the slab's middle
  const double dx = scene.dx;
  double sum = 0.0;
  for (int i = 0; i < p.n; ++i) {
    bool in_column = x.real[i * Dim + 1] > 0.0;
    for (int d = 0; d < Dim; d += 2)
      in_column = in_column && std::fabs(x.real[i * Dim + d] - 0.5 * dx) < 0.25 * dx;
    if (in_column && band.integer[i] != 0)
      sum += delta.real[i];
  }
  if (!(sum > 0.0))
    throw std::runtime_error("surface_tension.normalise_delta: the delta vanishes across a flat "
                             "surface with these interface choices");
  return 1.0 / (dx * sum);
}

} // namespace tensio
