#pragma once
// Reductions over the particles for diagnostics.csv and the case metrics: kinetic energy, the
// largest speed, the centre of mass and the extent of the liquid. Sums depend on the order of
// the partial sums, so these values (never the particle state) may differ in the last bits
// between thread counts.
#include "kernels/fields.hpp"
#include "kernels/neighbor_list.hpp"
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

// sum_i m_i |v_i|^2 / 2
template <int Dim>
double kinetic_energy(const VectorField<Dim>& v, const ScalarField& m, int n) {
  double energy = 0.0;
  Kokkos::parallel_reduce(
      "tensio::diagnostics::kinetic_energy", each_particle(n),
      KOKKOS_LAMBDA(const int i, double& s) {
        const Vec<Dim> vi = load<Dim>(v, i);
        s += 0.5 * m(i) * dot(vi, vi);
      },
      energy);
  return energy;
}

template <int Dim>
Totals<Dim> totals(const VectorField<Dim>& x, const VectorField<Dim>& v, const ScalarField& m,
                   int n) {
  Totals<Dim> t;
  double max_speed2 = 0.0;
  Kokkos::parallel_reduce(
      "tensio::diagnostics::mass", each_particle(n),
      KOKKOS_LAMBDA(const int i, double& s) { s += m(i); }, t.mass);
  t.kinetic_energy = kinetic_energy<Dim>(v, m, n);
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
    double moment = 0.0, lo = 0.0, hi = 0.0;
    Kokkos::parallel_reduce(
        "tensio::diagnostics::moment", each_particle(n),
        KOKKOS_LAMBDA(const int i, double& s) { s += m(i) * x(i, d); }, moment);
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
    t.center_of_mass[d] = moment / t.mass;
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
