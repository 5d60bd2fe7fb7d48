#pragma once
// The check that stops an unstable run: the first particle (lowest index) whose state is not
// finite, that has left the domain or whose density ratio rho / rho0 is out of bounds; and the
// fastest particle, for a kinetic energy past its budget. Min over indices is exact, so the answer
// does not depend on the thread count.
#include "kernels/diagnostics.hpp"
#include "kernels/fields.hpp"
#include "kernels/vec.hpp"

namespace tensio::state_check {

enum Reason : int {
  ok = 0,
  non_finite = 1,
  left_domain = 2,
  density_ratio = 3,
  kinetic_energy = 4
};

struct Finding {
  int index = -1; // -1: every particle is good
  int reason = ok;
};

template <int Dim>
struct Classify {
  VectorField<Dim> x, v;
  ScalarField rho;
  Vec<Dim> lo, hi;
  double rho_min, rho_max;
  KOKKOS_INLINE_FUNCTION int operator()(const int i) const {
    bool finite = compat::isfinite(rho(i));
    bool inside = true;
    for (int d = 0; d < Dim; ++d) {
      finite = finite && compat::isfinite(x(i, d)) && compat::isfinite(v(i, d));
      inside = inside && x(i, d) >= lo[d] && x(i, d) <= hi[d];
    }
    if (!finite)
      return non_finite;
    if (!inside)
      return left_domain;
    return rho(i) < rho_min || rho(i) > rho_max ? density_ratio : ok;
  }
};

template <int Dim>
Finding first_bad_particle(const VectorField<Dim>& x, const VectorField<Dim>& v,
                           const ScalarField& rho, const Vec<Dim>& lo, const Vec<Dim>& hi,
                           double rho_min, double rho_max, int n) {
  const Classify<Dim> why{x, v, rho, lo, hi, rho_min, rho_max};
  int first = n;
  Kokkos::parallel_reduce(
      "tensio::state_check::first_bad_particle", each_particle(n),
      KOKKOS_LAMBDA(const int i, int& m) {
        if (i < m && why(i) != ok)
          m = i;
      },
      Kokkos::Min<int>(first));
  Finding f;
  if (first < n) {
    f.index = first;
    Kokkos::parallel_reduce(
        "tensio::state_check::reason", Kokkos::RangePolicy<ExecSpace>(first, first + 1),
        KOKKOS_LAMBDA(const int i, int& r) { r = why(i); }, Kokkos::Max<int>(f.reason));
  }
  return f;
}

// Total kinetic energy and the fastest particle (the lowest index among equals: a max and then
// a min over indices, both exact, so the answer does not depend on the thread count).
struct Motion {
  double kinetic_energy = 0.0;
  int fastest = -1;
};

template <int Dim>
Motion motion(const VectorField<Dim>& v, const ScalarField& m, int n) {
  Motion result;
  result.kinetic_energy = diagnostics::kinetic_energy<Dim>(v, m, n);
  double top = 0.0;
  Kokkos::parallel_reduce(
      "tensio::state_check::top_speed", each_particle(n),
      KOKKOS_LAMBDA(const int i, double& s) {
        const Vec<Dim> vi = load<Dim>(v, i);
        if (dot(vi, vi) > s)
          s = dot(vi, vi);
      },
      Kokkos::Max<double>(top));
  int first = n;
  Kokkos::parallel_reduce(
      "tensio::state_check::fastest", each_particle(n),
      KOKKOS_LAMBDA(const int i, int& f) {
        const Vec<Dim> vi = load<Dim>(v, i);
        if (i < f && dot(vi, vi) == top)
          f = i;
      },
      Kokkos::Min<int>(first));
  result.fastest = first < n ? first : -1;
  return result;
}

} // namespace tensio::state_check
