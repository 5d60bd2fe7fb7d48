#pragma once
// The check that stops an unstable run: the first particle (lowest id) whose state is not
// finite, that has left the domain or whose density ratio rho / rho0 is out of bounds; and the
// fastest particle, for a kinetic energy past its budget. Min over ids is exact, so the answer
// depends neither on the thread count nor on the ranks. One pass (survey) finds the first bad
// particle, the kinetic energy and the time step's two maxima together; the reason and the fastest
// particle take a pass more only when a run fails.
#include "kernels/compat.hpp"
#include "kernels/fields.hpp"
#include "kernels/vec.hpp"

#include <climits>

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

// What one pass of the state check finds: the first bad particle (n: none), first by id where
// the ids are given (so that it is the same particle on any number of ranks, issue 19) and else
// by index, the kinetic energy
// sum_i m_i |v_i|^2 / 2 (for the energy budget), the largest |v|^2 and |a|^2, which the next
// step's time step takes instead of two passes of its own (v and a do not change in between),
// and with a Verlet skin the largest |x - x_binned|^2, which decides whether the binning that
// follows rebuilds the neighbour list.
// A min over ids or indices and a max are exact in any order; the sum is the reduction the
// kinetic energy always was (the same terms, partitioned and joined as before).
struct Survey {
  int first_bad;     // its index
  int first_bad_key; // its id, or its index without ids (INT_MAX: none)
  double kinetic_energy;
  double max_speed_squared;
  double max_acceleration_squared;
  double max_displacement_squared;
};

// What a particle is chosen by: its id where the ids are given, else its index.
KOKKOS_INLINE_FUNCTION int key(const IndexField& id, int i) {
  return id.extent(0) > 0 ? id(i) : i;
}

template <int Dim>
struct SurveyFunctor {
  using value_type = Survey;
  Classify<Dim> why;
  VectorField<Dim> a;
  ScalarField m;
  VectorField<Dim> x_binned; // empty: no skin, no displacement
  IndexField id;             // empty: first by index
  int n;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, Survey& s) const {
    const int k = key(id, i);
    if (k < s.first_bad_key && why(i) != ok) {
      s.first_bad_key = k;
      s.first_bad = i;
    }
    const Vec<Dim> vi = load<Dim>(why.v, i);
    const Vec<Dim> ai = load<Dim>(a, i);
    const double v2 = dot(vi, vi), a2 = dot(ai, ai);
    s.kinetic_energy += 0.5 * m(i) * v2;
    if (v2 > s.max_speed_squared)
      s.max_speed_squared = v2;
    if (a2 > s.max_acceleration_squared)
      s.max_acceleration_squared = a2;
    if (x_binned.extent(0) > 0) {
      const Vec<Dim> moved = load<Dim>(why.x, i) - load<Dim>(x_binned, i);
      const double moved2 = dot(moved, moved);
      if (moved2 > s.max_displacement_squared)
        s.max_displacement_squared = moved2;
    }
  }
  KOKKOS_INLINE_FUNCTION void init(Survey& s) const {
    s.first_bad = n;
    s.first_bad_key = INT_MAX;
    s.kinetic_energy = 0.0;
    s.max_speed_squared = 0.0;
    s.max_acceleration_squared = 0.0;
    s.max_displacement_squared = 0.0;
  }
  KOKKOS_INLINE_FUNCTION void join(TENSIO_JOIN_VOLATILE Survey& dst,
                                   const TENSIO_JOIN_VOLATILE Survey& src) const {
    if (src.first_bad_key < dst.first_bad_key) {
      dst.first_bad_key = src.first_bad_key;
      dst.first_bad = src.first_bad;
    }
    dst.kinetic_energy += src.kinetic_energy;
    if (src.max_speed_squared > dst.max_speed_squared)
      dst.max_speed_squared = src.max_speed_squared;
    if (src.max_acceleration_squared > dst.max_acceleration_squared)
      dst.max_acceleration_squared = src.max_acceleration_squared;
    if (src.max_displacement_squared > dst.max_displacement_squared)
      dst.max_displacement_squared = src.max_displacement_squared;
  }
};

// why: the particles' x, v and rho, and the bounds they must keep; x_binned: the positions of the
// last binning (empty without a skin); id: the particles' ids (empty: the first bad by index)
template <int Dim>
Survey survey(const Classify<Dim>& why, const VectorField<Dim>& a, const ScalarField& m, int n,
              const VectorField<Dim>& x_binned = {}, const IndexField& id = {}) {
  const SurveyFunctor<Dim> f{why, a, m, x_binned, id, n};
  Survey s{};
  Kokkos::parallel_reduce("tensio::state_check::survey", each_particle(n), f, s);
  return s;
}

// Why particle i is bad (the failure path only: one more pass over one particle).
template <int Dim>
int reason(const Classify<Dim>& why, int i) {
  int r = ok;
  Kokkos::parallel_reduce(
      "tensio::state_check::reason", Kokkos::RangePolicy<ExecSpace>(i, i + 1),
      KOKKOS_LAMBDA(const int k, int& q) { q = why(k); }, Kokkos::Max<int>(r));
  return r;
}

// The first bad particle and why (survey's first_bad, with its reason).
template <int Dim>
Finding first_bad_particle(const VectorField<Dim>& x, const VectorField<Dim>& v,
                           const VectorField<Dim>& a, const ScalarField& m, const ScalarField& rho,
                           const Vec<Dim>& lo, const Vec<Dim>& hi, double rho_min, double rho_max,
                           int n) {
  const Classify<Dim> why{x, v, rho, lo, hi, rho_min, rho_max};
  const Survey s = survey<Dim>(why, a, m, n);
  Finding f;
  if (s.first_bad < n) {
    f.index = s.first_bad;
    f.reason = reason<Dim>(why, s.first_bad);
  }
  return f;
}

// The fastest particle, for a kinetic energy past its budget: the index of the lowest id (or,
// without ids, the lowest index) whose |v|^2 is the largest (survey's, exact); -1 for none.
template <int Dim>
int fastest(const VectorField<Dim>& v, double max_speed_squared, int n, const IndexField& id = {}) {
  using Lowest = Kokkos::MinLoc<int, int>;
  typename Lowest::value_type first;
  Kokkos::parallel_reduce(
      "tensio::state_check::fastest", each_particle(n),
      KOKKOS_LAMBDA(const int i, typename Lowest::value_type& f) {
        const Vec<Dim> vi = load<Dim>(v, i);
        const int k = key(id, i);
        if (k < f.val && dot(vi, vi) == max_speed_squared) {
          f.val = k;
          f.loc = i;
        }
      },
      Lowest(first));
  return first.val < INT_MAX ? first.loc : -1;
}

} // namespace tensio::state_check
