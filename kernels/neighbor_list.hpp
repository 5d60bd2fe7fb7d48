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
// have come within r_c unlisted); every neighbour loop of a step reads a list, which hands it the
// pairs within r_c at the current positions, and none searches cells.
#include "kernels/fields.hpp"
#include "kernels/vec.hpp"

namespace tensio {

using NeighborIndex = Kokkos::View<int**, MemSpace>;

struct NeighborList {
  IndexField count;    // the entries of each particle's row
  NeighborIndex index; // index(i, k) for k < count(i); extent(1) is the rows' capacity
  // r_c^2 with a skin: the loops' pairs are those closer than r_c; without one, infinity: every
  // entry (all within r_c at the build)
  double cutoff_squared = 0.0;
};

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
    double r2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      rij[d] = xi[d] - x(j, d);
      r2 += rij[d] * rij[d];
    }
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

} // namespace tensio
