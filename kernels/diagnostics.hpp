#pragma once
// Reductions over the particles for diagnostics.csv and the case metrics: kinetic energy, the
// largest speed, the centre of mass and the extent of the liquid. The sums are reproducible
// (kernels/reproducible_sum.hpp), so that these values, like the particle state, have the same
// bits for any thread count and on any number of ranks; a max or a min is so in any order.
#include "kernels/fields.hpp"
#include "kernels/neighbor_list.hpp"
#include "kernels/reproducible_sum.hpp"
#include "kernels/vec.hpp"

namespace tensio::diagnostics {

template <int Dim>
struct Totals {
  double mass = 0.0;
  double kinetic_energy = 0.0;
  double max_speed = 0.0;
  Vec<Dim> center_of_mass = Vec<Dim>::zero();
  Vec<Dim> lower = Vec<Dim>::zero(); // smallest coordinate of any particle
  Vec<Dim> upper = Vec<Dim>::zero(); // largest coordinate of any particle
};

// The terms of the sums of Totals: m_i, m_i |v_i|^2 / 2 and m_i x_i.
template <int Dim>
struct TotalTerms {
  VectorField<Dim> x, v;
  ScalarField m;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, double (&t)[2 + Dim]) const {
    const Vec<Dim> vi = load<Dim>(v, i);
    t[0] = m(i);
    t[1] = 0.5 * m(i) * dot(vi, vi);
    for (int d = 0; d < Dim; ++d)
      t[2 + d] = m(i) * x(i, d);
  }
};

// The totals of the first n particles; count is the number of particles over every rank, and
// ranks combines the sums' passes over them (empty: one rank). The extent and the largest
// speed are this rank's.
template <int Dim>
Totals<Dim> totals(const VectorField<Dim>& x, const VectorField<Dim>& v, const ScalarField& m,
                   int n, long count, const reproducible::SumRanks& ranks = {}) {
  Totals<Dim> t;
  const auto sums =
      reproducible::sums<2 + Dim>("tensio::diagnostics::largest_terms", "tensio::diagnostics::sums",
                                  TotalTerms<Dim>{x, v, m}, n, count, ranks);
  t.mass = sums[0];
  t.kinetic_energy = sums[1];
  double max_speed2 = 0.0;
  Kokkos::parallel_reduce(
      "tensio::diagnostics::max_speed", each_particle(n),
      KOKKOS_LAMBDA(const int i, double& s) {
        double v2 = 0.0;
        for (int d = 0; d < Dim; ++d)
          v2 += v(i, d) * v(i, d);
        if (v2 > s)
          s = v2;
      },
      Kokkos::Max<double>(max_speed2));
  t.max_speed = n > 0 ? std::sqrt(max_speed2) : 0.0;
  for (int d = 0; d < Dim; ++d) {
    double lo = 0.0, hi = 0.0;
    Kokkos::parallel_reduce(
        "tensio::diagnostics::lower", each_particle(n),
        KOKKOS_LAMBDA(const int i, double& s) {
          if (x(i, d) < s)
            s = x(i, d);
        },
        Kokkos::Min<double>(lo));
    Kokkos::parallel_reduce(
        "tensio::diagnostics::upper", each_particle(n),
        KOKKOS_LAMBDA(const int i, double& s) {
          if (x(i, d) > s)
            s = x(i, d);
        },
        Kokkos::Max<double>(hi));
    t.center_of_mass[d] = sums[2 + d] / t.mass;
    t.lower[d] = lo;
    t.upper[d] = hi;
  }
  return t;
}

// The number of (i, j) neighbour pairs, j != i within r_c: the work of one neighbour loop.
template <int Dim>
double neighbour_pairs(const NeighborList& neighbors, const VectorField<Dim>& x, int n) {
  double pairs = 0.0;
  Kokkos::parallel_reduce(
      "tensio::diagnostics::neighbour_pairs", each_particle(n),
      KOKKOS_LAMBDA(const int i, double& s) {
        int count = 0;
        for_each_neighbor(neighbors, x, i, load<Dim>(x, i),
                          [&](const int, const Vec<Dim>&, double) { ++count; });
        s += count;
      },
      pairs);
  return pairs;
}

} // namespace tensio::diagnostics
