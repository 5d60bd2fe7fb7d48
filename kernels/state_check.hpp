#pragma once
// The check that stops an unstable run: the first particle (lowest index) whose state is not
// finite or that has left the domain. Min over indices is exact, so the answer does not depend
// on the thread count.
#include "kernels/fields.hpp"
#include "kernels/vec.hpp"

namespace tensio::state_check {

enum Reason : int { ok = 0, non_finite = 1, left_domain = 2 };

struct Finding {
  int index = -1; // -1: every particle is good
  int reason = ok;
};

template <int Dim>
struct Classify {
  VectorField<Dim> x, v;
  ScalarField rho;
  Vec<Dim> lo, hi;
  KOKKOS_INLINE_FUNCTION int operator()(const int i) const {
    bool finite = compat::isfinite(rho(i));
    bool inside = true;
    for (int d = 0; d < Dim; ++d) {
      finite = finite && compat::isfinite(x(i, d)) && compat::isfinite(v(i, d));
      inside = inside && x(i, d) >= lo[d] && x(i, d) <= hi[d];
    }
    return !finite ? non_finite : (!inside ? left_domain : ok);
  }
};

template <int Dim>
Finding first_bad_particle(const VectorField<Dim>& x, const VectorField<Dim>& v,
                           const ScalarField& rho, const Vec<Dim>& lo, const Vec<Dim>& hi, int n) {
  const Classify<Dim> why{x, v, rho, lo, hi};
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

} // namespace tensio::state_check
