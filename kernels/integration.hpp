#pragma once
// Kick-drift-kick (velocity Verlet) integration, density advanced with the drift
// (methods.md, "Fluid model"):
//   v^(n+1/2) = v^n + dt/2 a^n;  x^(n+1) = x^n + dt v^(n+1/2);  rho^(n+1) = rho^n + dt drho/dt;
//   v^(n+1) = v^(n+1/2) + dt/2 a^(n+1).
#include "kernels/fields.hpp"

namespace tensio::integration {

template <int Dim>
void kick(const VectorField<Dim>& v, const VectorField<Dim>& a, double half_dt, int n) {
  Kokkos::parallel_for(
      "tensio::integration::kick", each_particle(n), KOKKOS_LAMBDA(const int i) {
        for (int d = 0; d < Dim; ++d)
          v(i, d) += half_dt * a(i, d);
      });
}

// rho_min floors the density (rho0 for a liquid that sustains no tension: a particle that
// separates from its neighbours, as spray, keeps rho0 instead of expanding, so that it meets a
// wall or the liquid again at p >= 0 rather than at a density deficit that no pressure resists).
template <int Dim>
void drift(const VectorField<Dim>& x, const VectorField<Dim>& v, const ScalarField& rho,
           const ScalarField& drho, double dt, double rho_min, int n) {
  Kokkos::parallel_for(
      "tensio::integration::drift", each_particle(n), KOKKOS_LAMBDA(const int i) {
        for (int d = 0; d < Dim; ++d)
          x(i, d) += dt * v(i, d);
        const double r = rho(i) + dt * drho(i);
        rho(i) = r > rho_min ? r : rho_min;
      });
}

} // namespace tensio::integration
