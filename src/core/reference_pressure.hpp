#pragma once
// The reference pressure of the balanced surface force (kernels/surface_force.hpp): the Laplace
// pressure (d - 1) sigma / R_eq of a disk (2D) or sphere (3D) of the liquid's initial volume. It
// is subtracted from every pressure of the momentum equation's pressure term. Over a full kernel
// support that changes nothing (sum_j (V_i^2 + V_j^2) grad W_ij vanishes); on a disordered
// arrangement it removes the zeroth-order error that the Laplace pressure, a hundred times the
// dynamic pressure of a drop's oscillation, would otherwise drive (a force p sum_j ... grad W_ij
// on every particle of an uneven lattice). Set from the scene, so that a restart and every rank
// use the same value.
#include "core/energy_budget.hpp"
#include "kernels/constants.hpp"

#include <cmath>

namespace tensio {

inline double laplace_reference_pressure(const Scene& scene) {
  const double volume = shape_measure(scene).volume;
  if (!(volume > 0.0))
    return 0.0;
  const double radius =
      scene.dimension == 2 ? std::sqrt(volume / pi) : std::cbrt(3.0 * volume / (4.0 * pi));
  return (scene.dimension - 1) * scene.sigma / radius;
}

// The pressure term's reference pressure and the equation of state's background pressure: the
// Laplace pressure above under the balanced force, 0 under every other.
inline double reference_pressure(const Scene& scene) {
  return scene.surface_tension.balanced() ? laplace_reference_pressure(scene) : 0.0;
}

} // namespace tensio
