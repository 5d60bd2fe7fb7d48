#pragma once
// The neighbour list: for each particle i of one set, the particles j of a set (the same one or
// another) with |r_i - r_j| < r_c, in compressed rows (the CSR layout of Cabana's VerletList):
// the neighbours of i are index(offsets(i)) .. index(offsets(i + 1) - 1), in the cells' order
// (cell by cell, then by sorted index; see cell_grid.hpp). The binning stage builds the lists
// (binning.hpp): the liquid's own and, with walls, one from the liquid to the wall particles and
// one from the wall particles to the liquid. Every neighbour loop of a step reads a list; none
// searches cells.
#include "kernels/fields.hpp"
#include "kernels/vec.hpp"

namespace tensio {

struct NeighborList {
  IndexField offsets; // one more than the particles the list is for
  IndexField index;   // into the set of neighbours (at least offsets(n) entries)
};

// Calls f(j, r_ij, |r_ij|) for every neighbour j of particle i, at the position xi of i and the
// positions x of the neighbours' set, r_ij = xi - x_j, in the list's order. A gather, so each i
// sums its terms in the same order on every backend and for every thread count.
template <int Dim, class X, class F>
KOKKOS_INLINE_FUNCTION void for_each_neighbor(const NeighborList& list, const X& x, int i,
                                              const Vec<Dim>& xi, F&& f) {
  const int end = list.offsets(i + 1);
  for (int k = list.offsets(i); k < end; ++k) {
    const int j = list.index(k);
    Vec<Dim> rij;
    double r2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      rij[d] = xi[d] - x(j, d);
      r2 += rij[d] * rij[d];
    }
    f(j, rij, compat::sqrt(r2));
  }
}

} // namespace tensio
