#pragma once
// The viscous normal mode of a free liquid drop (disk in 2D, sphere in 3D) in a void: linear
// theory at any viscosity, of which Rayleigh's frequency and Lamb's decay rate are the inviscid
// and the small-viscosity limits (methods in README.md, "The oscillating drop's reference").
// Host-side maths, no Kokkos.
namespace tensio {

struct NormalMode {
  double decay_rate = 0.0;        // gamma of the amplitude, exp(-gamma t) (1/s)
  double angular_frequency = 0.0; // omega of the damped oscillation (rad/s)
  bool converged = false;         // false where no oscillating root was found (an overdamped mode)
};

// Mode n of a drop of radius R, density rho, surface tension sigma and viscosity mu, in
// dimension 2 or 3: the root s = -gamma + i omega of the characteristic equation of the
// linearised Navier-Stokes equations with a stress-free surface held by surface tension
// (Chandrasekhar 1959, Proc. London Math. Soc. 9, 141; Reid 1960, Q. Appl. Math. 18, 86; the
// plane problem in the same way with cylindrical functions), found by Newton's method from
// Lamb's s0 = -gamma_Lamb + i omega0. mu = 0 gives Rayleigh's omega0 and gamma = 0. Above a
// critical Oh (for n = 2 about 0.85 in 2D, 0.77 in 3D) the mode is overdamped, and not converged.
NormalMode viscous_normal_mode(int dimension, int n, double radius, double rho, double sigma,
                               double mu);

} // namespace tensio
