#pragma once
// K sums over the particles whose values do not depend on the order of their terms: the same
// bits for any thread count and on any number of ranks, by the pre-rounding of
// kernels/reproducible_dot.hpp (a grid per sum from its largest |term| over every rank, the
// terms' two fixed-point parts summed as 64-bit integers): the diagnostics' totals and the
// implicit viscosity's dot products, where a plain reduction's last bits follow the thread count.
#include "kernels/reproducible_dot.hpp"

#include <functional>
#include <vector>

namespace tensio::reproducible {

template <int K>
struct Maxima {
  double v[K];
};

template <int K>
struct PartSums {
  std::int64_t first[K], second[K];
};

// First pass: the largest |term| of each sum (a max is exact in any order). Terms(i, t) writes
// particle i's K terms into t.
template <int K, class Terms>
struct LargestTerms {
  using value_type = Maxima<K>;
  Terms terms;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, value_type& l) const {
    double t[K];
    terms(i, t);
    for (int k = 0; k < K; ++k) {
      const double m = magnitude(t[k]);
      if (m > l.v[k])
        l.v[k] = m;
    }
  }
  KOKKOS_INLINE_FUNCTION void init(value_type& l) const {
    for (int k = 0; k < K; ++k)
      l.v[k] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION void join(TENSIO_JOIN_VOLATILE value_type& dst,
                                   const TENSIO_JOIN_VOLATILE value_type& src) const {
    for (int k = 0; k < K; ++k)
      if (src.v[k] > dst.v[k])
        dst.v[k] = src.v[k];
  }
};

// Second pass: the terms' parts on their grids, summed as integers.
template <int K, class Terms>
struct TermParts {
  using value_type = PartSums<K>;
  Terms terms;
  Kokkos::Array<Grid, K> grids;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, value_type& s) const {
    double t[K];
    terms(i, t);
    for (int k = 0; k < K; ++k) {
      if (grids[k].to_first == 0.0) // an all-zero or non-finite sum: no cast of a NaN
        continue;
      std::int64_t first, second;
      split(t[k], grids[k], first, second);
      s.first[k] += first;
      s.second[k] += second;
    }
  }
  KOKKOS_INLINE_FUNCTION void init(value_type& s) const {
    for (int k = 0; k < K; ++k)
      s.first[k] = s.second[k] = 0;
  }
  KOKKOS_INLINE_FUNCTION void join(TENSIO_JOIN_VOLATILE value_type& dst,
                                   const TENSIO_JOIN_VOLATILE value_type& src) const {
    for (int k = 0; k < K; ++k) {
      dst.first[k] += src.first[k];
      dst.second[k] += src.second[k];
    }
  }
};

// What the sums need of the ranks; left empty, the sums are one rank's.
struct SumRanks {
  std::function<void(std::vector<double>&)> max; // element-wise maxima over ranks, in place
  std::function<void(std::vector<long>&)> sum;   // element-wise integer sums over ranks
};

// The K sums over the first n particles on every rank, count terms each over all ranks, from this
// rank's largest |term| of each (the first pass, which a kernel that writes the terms' factors can
// take as it goes): the maxima over ranks set the grids, and one more pass, label_parts, sums the
// parts.
template <int K, class Terms>
Kokkos::Array<double, K> sums_from(const char* label_parts, const Maxima<K>& largest,
                                   const Terms& terms, int n, long count,
                                   const SumRanks& ranks = {}) {
  static_assert(sizeof(long) == sizeof(std::int64_t), "the ranks' integer sums are 64-bit");
  std::vector<double> most(largest.v, largest.v + K);
  if (ranks.max)
    ranks.max(most);
  Kokkos::Array<Grid, K> grids;
  for (int k = 0; k < K; ++k)
    grids[k] = grid(most[k], count);
  PartSums<K> parts;
  Kokkos::parallel_reduce(label_parts, each_particle(n), TermParts<K, Terms>{terms, grids}, parts);
  std::vector<long> integers;
  for (int k = 0; k < K; ++k) {
    integers.push_back(parts.first[k]);
    integers.push_back(parts.second[k]);
  }
  if (ranks.sum)
    ranks.sum(integers);
  Kokkos::Array<double, K> out;
  for (int k = 0; k < K; ++k)
    out[k] = value(grids[k], integers[2 * k], integers[2 * k + 1]);
  return out;
}

// The same in two passes, the first labelled label_largest.
template <int K, class Terms>
Kokkos::Array<double, K> sums(const char* label_largest, const char* label_parts,
                              const Terms& terms, int n, long count, const SumRanks& ranks = {}) {
  Maxima<K> largest;
  Kokkos::parallel_reduce(label_largest, each_particle(n), LargestTerms<K, Terms>{terms}, largest);
  return sums_from<K>(label_parts, largest, terms, n, count, ranks);
}

} // namespace tensio::reproducible
