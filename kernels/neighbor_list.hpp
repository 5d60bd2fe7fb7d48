#pragma once
// The neighbour list: for each particle i of one set, the particles j of a set (the same one or
// another) that were within the list's reach r_c + skin of i when it was built, in rows of a
// fixed capacity (the 2D layout of Cabana's VerletList): the candidates of i are index(i, 0) ..
// index(i, count(i) - 1), in the order of the neighbours' ids (binning.hpp), so that a sum over
// a row does not depend on where the particles lie in memory, on when the list was built, nor on
// the cells' size. The index's layout is the memory space's default, so that a row is contiguous on
// a CPU and a GPU's threads read their rows' k-th entries together. One search of the cells fills
// the rows and finds the longest (binning.hpp), where a compressed layout counts in one search
// and fills in a second. The binning stage builds the lists: the liquid's own and, with walls,
// one from the liquid to the wall particles and one from the wall particles to the liquid. With a
// Verlet skin the list is rebuilt only once a particle has moved skin / 2 since (no pair can then
// have come within r_c unlisted); every neighbour loop of a step reads a list, and none searches
// cells: for_each_neighbor hands a loop the pairs within r_c at the current positions, and
// sum_over_pairs, the heaviest loops' sum, every entry with the pair's F_ij, zero beyond r_c,
// which the pair_kernel stage computed once for all of them (kernels/pair_kernel.hpp).
#include "kernels/fields.hpp"
#include "kernels/gather.hpp"
#include "kernels/vec.hpp"

#include <stdexcept>
#include <string>

namespace tensio {

using NeighborIndex = Kokkos::View<int**, MemSpace>;

struct NeighborList {
  IndexField count;    // the entries of each particle's row
  NeighborIndex index; // index(i, k) for k < count(i); extent(1) is the rows' capacity
  // r_c^2 with a skin: the loops' pairs are those closer than r_c; without one, infinity: every
  // entry (all within r_c at the build)
  double cutoff_squared = 0.0;
};

// r_ij = xi - x_j, and returns |r_ij|^2.
template <int Dim, class X>
KOKKOS_INLINE_FUNCTION double separation(const Vec<Dim>& xi, const X& x, int j, Vec<Dim>& rij) {
  double r2 = 0.0;
  for (int d = 0; d < Dim; ++d) {
    rij[d] = xi[d] - x(j, d);
    r2 += rij[d] * rij[d];
  }
  return r2;
}

// Calls f(j, r_ij, |r_ij|^2) for every entry j of particle i's row, whether or not within r_c,
// at the position xi of i and the positions x of the neighbours' set, r_ij = xi - x_j, in the
// list's order: for storage laid out like the list's rows (the implicit solve's matrix).
template <int Dim, class X, class F>
KOKKOS_INLINE_FUNCTION void for_each_listed(const NeighborList& list, const X& x, int i,
                                            const Vec<Dim>& xi, F&& f) {
  const int end = list.count(i);
  for (int k = 0; k < end; ++k) {
    const int j = list.index(i, k);
    Vec<Dim> rij;
    const double r2 = separation(xi, x, j, rij);
    f(j, rij, r2);
  }
}

// Calls f(j, r_ij, |r_ij|) for every neighbour j of particle i within r_c, in the list's order.
// A gather, so each i sums its terms in the same order on every backend and for every thread
// count.
template <int Dim, class X, class F>
KOKKOS_INLINE_FUNCTION void for_each_neighbor(const NeighborList& list, const X& x, int i,
                                              const Vec<Dim>& xi, F&& f) {
  const double cutoff_squared = list.cutoff_squared;
  for_each_listed<Dim>(list, x, i, xi, [&](const int j, const Vec<Dim>& rij, const double r2) {
    if (r2 < cutoff_squared)
      f(j, rij, compat::sqrt(r2));
  });
}

// Calls f(k, j, r_ij) for every neighbour j of particle i within r_c that is flagged
// (flags(j) != 0), k its entry in i's row (where the pairs' kernel holds its W_ij and F_ij), in
// the list's order: the flag is read before the distance is taken, so a loop over a set (the
// band) pays no distance for the entries off it, and none takes a square root.
template <int Dim, class X, class F>
KOKKOS_INLINE_FUNCTION void for_each_flagged_neighbor(const NeighborList& list, const X& x,
                                                      const IndexField& flags, int i,
                                                      const Vec<Dim>& xi, F&& f) {
  const int end = list.count(i);
  for (int k = 0; k < end; ++k) {
    const int j = list.index(i, k);
    if (flags(j) == 0)
      continue;
    Vec<Dim> rij;
    const double r2 = separation(xi, x, j, rij);
    if (r2 < list.cutoff_squared)
      f(k, j, rij);
  }
}

// The smoothing kernel of each entry of a list's rows, at the positions of one force evaluation
// (the pair_kernel stage, kernels/pair_kernel.hpp): W_ij and F_ij = dW/dr / r for the entries
// within r_c, zero beyond, laid out like the list's index. w is empty where no stage of the plan
// computes a colour.
using PairValues = Kokkos::View<double**, MemSpace>;
struct PairKernel {
  PairValues w; // W_ij
  PairValues f; // F_ij: grad_i W_ij = F_ij r_ij
};

// Throws std::logic_error, naming the loop, where the pairs' values do not hold the list's rows
// (a caller that skipped the pair_kernel stage, or a plan without W_ij that computes a colour):
// on the host, before the loop reads them.
inline void require_pairs(const NeighborList& list, const PairValues& values, const char* loop) {
  if (values.extent(0) < list.index.extent(0) || values.extent(1) < list.index.extent(1))
    throw std::logic_error(std::string(loop) + " reads the pairs' kernel, which was not computed "
                                               "for this list (the pair_kernel stage)");
}

// Returns the N sums over the neighbours j of particle i within r_c of the terms
// term(j, r_ij, |r_ij|^2, F_ij, t) writes into the Vec<N> t (zero before), F_ij read from the
// pairs' kernel. term is called for every entry of the row, within r_c or not (a Verlet skin's
// rows hold entries beyond), with no branch on the distance: on moving particles that branch
// is taken at random, and its mispredictions nearly doubled the momentum loop's time
// (bench/results/cpu/pair_kernel_simd.md). So:
// - every term must have the factor F_ij, which is zero beyond r_c, so that the entries beyond
//   r_c add zeros, and reads what it reads unconditionally (their r is finite and positive, so
//   the pair's values are too). An added zero leaves a sum's bits as they were (a sum starts at
//   +0 and, rounding to nearest, is never -0);
// - term reads fields through gathers (kernels/gather.hpp), as x is read.
// Where the build has SIMD loops (TENSIO_SIMD_SUM), the row is summed in lanes; elsewhere (GPUs,
// the default host build), in the row's order. Either way each particle's sums have one order,
// whatever the thread count.
template <int N, int Dim, class X, class F>
KOKKOS_INLINE_FUNCTION Vec<N> sum_over_pairs(const NeighborList& list, const PairKernel& pairs,
                                             const X& x, int i, const Vec<Dim>& xi, F&& term) {
  static_assert(N >= 1 && N <= 9, "a row sums one to nine terms");
  const auto row = gather_row(list.index, i);
  const auto f_row = gather_row(pairs.f, i);
  const int end = list.count(i);
  // scalars, not an array: GCC 12 does not vectorise a reduction of an array section
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0, s4 = 0.0, s5 = 0.0, s6 = 0.0, s7 = 0.0, s8 = 0.0;
  TENSIO_SIMD_SUM(s0, s1, s2, s3, s4, s5, s6, s7, s8)
  for (int k = 0; k < end; ++k) {
    const int j = row(k);
    Vec<Dim> rij;
    double r2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      rij[d] = xi[d] - x(j, d);
      r2 += rij[d] * rij[d];
    }
    Vec<N> t = Vec<N>::zero();
    term(j, rij, r2, f_row(k), t);
    s0 += t[0];
    if constexpr (N > 1)
      s1 += t[1 % N];
    if constexpr (N > 2)
      s2 += t[2 % N];
    if constexpr (N > 3)
      s3 += t[3 % N];
    if constexpr (N > 4)
      s4 += t[4 % N];
    if constexpr (N > 5)
      s5 += t[5 % N];
    if constexpr (N > 6)
      s6 += t[6 % N];
    if constexpr (N > 7)
      s7 += t[7 % N];
    if constexpr (N > 8)
      s8 += t[8 % N];
  }
  const double all[9] = {s0, s1, s2, s3, s4, s5, s6, s7, s8};
  Vec<N> result;
  for (int s = 0; s < N; ++s)
    result[s] = all[s];
  return result;
}

// Returns the sum over the entries of particle i's row of term(j, W_ij), W_ij read from the
// pairs' kernel: zero beyond r_c, so no distance is taken and every entry is summed (an entry
// beyond r_c adds an exact zero), in the row's order or in SIMD lanes.
template <class F>
KOKKOS_INLINE_FUNCTION double sum_of_kernel_values(const NeighborList& list,
                                                   const PairKernel& pairs, int i, F&& term) {
  const auto row = gather_row(list.index, i);
  const auto w_row = gather_row(pairs.w, i);
  const int end = list.count(i);
  double s = 0.0;
  TENSIO_SIMD_SUM(s)
  for (int k = 0; k < end; ++k)
    s += term(row(k), w_row(k));
  return s;
}

} // namespace tensio
