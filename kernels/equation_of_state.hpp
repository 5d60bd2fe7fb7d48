#pragma once
// Tait equation of state (methods.md, "Fluid model"):
//   p = p_b + rho0 c0^2 / gamma [ (rho / rho0)^gamma - 1 ],
// the bracket optionally floored at p_min (0: a liquid that sustains no tension, which keeps
// stretched free-surface particles from the tensile instability). The background pressure p_b is
// 0 except under the balanced surface force, where it is that force's reference pressure p_ref
// (src/core/reference_pressure.hpp): rho0 is then the liquid's density at the Laplace pressure of
// its volume, so that a drop at rest is at rho0 and its volumes m / rho0 fill its shape. With p_b
// = 0 the Laplace pressure compresses it by p_ref / (rho0 c0^2), 1 % at the c0 rule in 2D, which
// lengthens the oscillating drop's period by about 1 % at every resolution.
#include "kernels/compat.hpp"
#include "kernels/fields.hpp"

#include <cmath>

namespace tensio::equation_of_state {

struct Tait {
  double rho0 = 1000.0;
  double c0 = 10.0;
  double gamma = 7.0;
  double p_min = -1e300; // no floor
  double p_background = 0.0;
  KOKKOS_INLINE_FUNCTION double pressure(double rho) const {
    const double p = rho0 * c0 * c0 / gamma * (compat::pow(rho / rho0, gamma) - 1.0);
    return p_background + (p > p_min ? p : p_min);
  }
  // the density of pressure p (p - p_b above the floor); rho0 at p_b, whatever c0
  double density(double p) const {
    if (p == p_background)
      return rho0;
    return rho0 * std::pow(1.0 + gamma * (p - p_background) / (rho0 * c0 * c0), 1.0 / gamma);
  }
};

// p_i by the Tait law, and V_i = m_i / rho_i, the volume that every neighbour sum weighs with
// (computed once here rather than in each pair of each sum).
inline void pressure(const Tait& eos, const ScalarField& m, const ScalarField& rho,
                     const ScalarField& p, const ScalarField& volume, int n) {
  Kokkos::parallel_for(
      "tensio::equation_of_state::tait", each_particle(n), KOKKOS_LAMBDA(const int i) {
        p(i) = eos.pressure(rho(i));
        volume(i) = m(i) / rho(i);
      });
}

// V_i = m_i / rho_i alone, for plans without a pressure (geometry-only analyses).
inline void volumes(const ScalarField& m, const ScalarField& rho, const ScalarField& volume,
                    int n) {
  Kokkos::parallel_for(
      "tensio::equation_of_state::volume", each_particle(n),
      KOKKOS_LAMBDA(const int i) { volume(i) = m(i) / rho(i); });
}

} // namespace tensio::equation_of_state
