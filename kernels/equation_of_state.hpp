#pragma once
// Tait equation of state without background pressure (methods.md, "Fluid model"):
//   p = rho0 c0^2 / gamma [ (rho / rho0)^gamma - 1 ],
// optionally floored at p_min (0: a liquid that sustains no tension, which keeps stretched
// free-surface particles from the tensile instability).
#include "kernels/compat.hpp"
#include "kernels/fields.hpp"

namespace tensio::equation_of_state {

struct Tait {
  double rho0 = 1000.0;
  double c0 = 10.0;
  double gamma = 7.0;
  double p_min = -1e300; // no floor
  KOKKOS_INLINE_FUNCTION double pressure(double rho) const {
    const double p = rho0 * c0 * c0 / gamma * (compat::pow(rho / rho0, gamma) - 1.0);
    return p > p_min ? p : p_min;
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
