#pragma once
// The time step (methods.md, "Fluid model"):
//   dt = min( C h / (c0 + |v|max), 0.125 h^2 rho0 / eta, 0.25 sqrt(rho0 h^3 / (2 pi sigma)),
//             0.25 sqrt(h / |a|max) ),  C = 0.25 by default,
// where |a|max is the largest of |g| and every particle's |dv/dt|. The maxima come from the last
// state check's pass (kernels/state_check.hpp), or from max_norm where there was none yet; a
// max is exact in any order, so dt is the same for every thread count.
#include "kernels/smoothing_kernels.hpp"

#include <algorithm>
#include <limits>
#include <string>

namespace tensio::time_step {

struct Limits {
  double h = 1.0;
  double c0 = 1.0;
  double rho0 = 1000.0;
  double eta = 0.0;
  double sigma = 0.0;
  double gravity = 0.0; // |g|
  double cfl = 0.25;
};

struct Choice {
  double dt = 0.0;
  const char* limit = "";
};

template <int Dim>
double max_norm(const VectorField<Dim>& f, int n, const char* label) {
  double largest_squared = 0.0;
  Kokkos::parallel_reduce(
      label, each_particle(n),
      KOKKOS_LAMBDA(const int i, double& m) {
        double s = 0.0;
        for (int d = 0; d < Dim; ++d)
          s += f(i, d) * f(i, d);
        if (s > m)
          m = s;
      },
      Kokkos::Max<double>(largest_squared));
  return n > 0 ? std::sqrt(largest_squared) : 0.0; // none (a rank without particles): 0
}

// The smallest of the limits, and which one it was.
inline Choice choose(const Limits& l, double max_speed, double max_acceleration) {
  Choice c{l.cfl * l.h / (l.c0 + max_speed), "acoustic"};
  const auto consider = [&c](double dt, const char* name) {
    if (dt < c.dt) {
      c.dt = dt;
      c.limit = name;
    }
  };
  if (l.eta > 0.0)
    consider(0.125 * l.h * l.h * l.rho0 / l.eta, "viscous");
  if (l.sigma > 0.0)
    consider(0.25 * std::sqrt(l.rho0 * l.h * l.h * l.h / (2.0 * tensio::pi * l.sigma)),
             "capillary");
  const double a = std::max(max_acceleration, l.gravity);
  if (a > 0.0)
    consider(0.25 * std::sqrt(l.h / a), "body_force");
  return c;
}

} // namespace tensio::time_step
