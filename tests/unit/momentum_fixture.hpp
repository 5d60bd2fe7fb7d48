#pragma once
// The momentum tests' particles and their one call of the momentum stage: the lattice points of a
// disk or sphere, a set made from host arrays, binned in a box of half width half_width around
// the origin, its pressure from the Tait equation (rho0 1000, c0 5, gamma 7), and a from
// momentum::acceleration.
#include "core/host_fields.hpp"
#include "core/neighbor_grid.hpp"
#include "kernels/equation_of_state.hpp"
#include "kernels/momentum.hpp"
#include "kernels/pair_kernel.hpp"

#include <array>
#include <vector>

namespace tensio::test {

// The integer lattice points (i, j, k) with i^2 + j^2 + k^2 <= per_radius^2 (k = 0 in 2D), k
// outermost and i innermost.
template <int Dim>
std::vector<std::array<int, 3>> lattice_ball(int per_radius) {
  std::vector<std::array<int, 3>> points;
  const int kz = Dim == 3 ? per_radius : 0;
  for (int k = -kz; k <= kz; ++k)
    for (int j = -per_radius; j <= per_radius; ++j)
      for (int i = -per_radius; i <= per_radius; ++i)
        if (i * i + j * j + k * k <= per_radius * per_radius)
          points.push_back({i, j, k});
  return points;
}

template <int Dim>
Particles<Dim> particles_from(const std::vector<double>& x, const std::vector<double>& v,
                              const std::vector<double>& rho, const std::vector<double>& m) {
  Particles<Dim> p;
  p.allocate_state(static_cast<int>(rho.size()));
  from_host(HostField{"x", Dim, false, x, {}}, p.x);
  from_host(HostField{"v", Dim, false, v, {}}, p.v);
  from_host(HostField{"rho", 1, false, rho, {}}, p.rho);
  from_host(HostField{"m", 1, false, m, {}}, p.m);
  p.allocate_derived({{"p", FieldKind::scalar}, {"volume", FieldKind::scalar}});
  return p;
}

// Returns the grid the set was binned in, whose neighbour list later stages of a test may use.
template <int Dim, class Shape>
NeighborGrid<Dim> accelerate(Particles<Dim>& p, const smoothing::Kernel<Shape, Dim>& kernel,
                             const momentum::Terms<Dim>& terms, double half_width) {
  Vec<Dim> lo, hi;
  for (int d = 0; d < Dim; ++d) {
    lo[d] = -half_width;
    hi[d] = half_width;
  }
  NeighborGrid<Dim> grid(lo, hi, kernel.support_radius);
  grid.bin(p);
  equation_of_state::pressure({1000.0, 5.0, 7.0}, p.m, p.rho, p.scalar("p"), p.scalar("volume"),
                              p.n);
  PairKernel pairs;
  pair_kernel::values(grid.neighbors(), kernel, p.x, false, pairs, p.n);
  momentum::acceleration(grid.neighbors(), pairs, terms, p.x, p.v, p.m, p.rho, p.scalar("volume"),
                         p.scalar("p"), p.a, p.n);
  return grid;
}

} // namespace tensio::test
