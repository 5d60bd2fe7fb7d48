#pragma once
// The binning stage: cell key per particle, a stable sort by key (a counting sort whose order
// inside each cell is the previous order, so the result is the same for any thread count), the
// cell offsets, and the neighbour lists the neighbour loops read. Integer atomics count and place
// particles; the placement order they give is then made canonical by ordering each cell by previous
// index, so no result depends on thread timing. The physics stages contain no atomics.
#include "kernels/cell_grid.hpp"
#include "kernels/neighbor_list.hpp"

#include <stdexcept>

namespace tensio::binning {

// Sorts the n particles at x by cell, stably: fills key (the cell of each particle; those from
// `owned` on are ghosts, grid.parts = 2, whose keys follow the owned particles': cell c of a ghost
// has key total + c), grid.cell_start (the cell offsets) and perm (perm(k) = index before sorting
// of the k-th particle after sorting). count holds grid.parts * grid.total + 1 entries, all zero,
// and is left zero: the placement counts each cell back down to zero, so a View zeroed once, when
// it is allocated, serves every binning without a fill (four launches, not seven).
template <int Dim>
void sort_by_cell(const CellGrid<Dim>& grid, const VectorField<Dim>& x, const IndexField& key,
                  const IndexField& count, const IndexField& perm, int n, int owned) {
  const int ghost_shift = grid.total;
  const int total = grid.parts * grid.total;
  const IndexField start = grid.cell_start;
  Kokkos::parallel_for(
      "tensio::binning::cell_key", each_particle(n), KOKKOS_LAMBDA(const int i) {
        const int c = grid.key(load<Dim>(x, i)) + (i < owned ? 0 : ghost_shift);
        key(i) = c;
        Kokkos::atomic_add(&count(c), 1);
      });
  Kokkos::parallel_scan(
      "tensio::binning::cell_offsets", Kokkos::RangePolicy<ExecSpace>(0, total + 1),
      KOKKOS_LAMBDA(const int c, int& offset, const bool final) {
        const int in_cell = c < total ? count(c) : 0;
        if (final)
          start(c) = offset;
        offset += in_cell;
      });
  Kokkos::parallel_for(
      "tensio::binning::place", each_particle(n), KOKKOS_LAMBDA(const int i) {
        const int c = key(i);
        perm(start(c) + Kokkos::atomic_fetch_add(&count(c), -1) - 1) = i;
      });
  Kokkos::parallel_for(
      "tensio::binning::order_within_cells", Kokkos::RangePolicy<ExecSpace>(0, total),
      KOKKOS_LAMBDA(const int c) {
        // insertion sort: cells hold about (r_c/dx)^Dim particles
        for (int k = start(c) + 1; k < start(c + 1); ++k) {
          const int value = perm(k);
          int m = k - 1;
          while (m >= start(c) && perm(m) > value) {
            perm(m + 1) = perm(m);
            --m;
          }
          perm(m + 1) = value;
        }
      });
}

// Insertion sort of row i's first `length` entries by id: a row holds tens to a few hundred
// neighbours, gathered cell by cell, each cell's in memory order.
KOKKOS_INLINE_FUNCTION void order_row_by_id(const NeighborIndex& index, const IndexField& id,
                                            const int i, const int length) {
  for (int k = 1; k < length; ++k) {
    const int j = index(i, k);
    const int id_j = id(j);
    int m = k - 1;
    while (m >= 0 && id(index(i, m)) > id_j) {
      index(i, m + 1) = index(i, m);
      --m;
    }
    index(i, m + 1) = j;
  }
}

// The neighbour list (neighbor_list.hpp) of n query points among the particles binned on grid
// (positions x), in one search: each query's neighbours, as many as its row holds, and their
// number. With Pairs::same_set the queries are those particles themselves. Each row is then put
// in the order of the neighbours' ids (id(j), ascending), so that every sum over a row is taken
// in an order that depends on which particles are neighbours and on nothing else: not on where
// the particles lie in memory (which a Verlet skin changes, re-sorting only when it rebuilds),
// nor on the cell they were binned in, nor on the cells' size (r_c + skin). Returns the longest
// row's count, so that the caller can widen list.index and call again when a row was cut short.
template <Pairs P, int Dim>
int neighbour_list(const CellGrid<Dim>& grid, const VectorField<Dim>& x,
                   const VectorField<Dim>& queries, const IndexField& id, const NeighborList& list,
                   int n) {
  const IndexField count = list.count;
  const NeighborIndex index = list.index;
  const int capacity = static_cast<int>(index.extent(1));
  int longest = 0;
  Kokkos::parallel_reduce(
      "tensio::binning::neighbour_list", each_particle(n),
      KOKKOS_LAMBDA(const int i, int& most) {
        // Every candidate is written to the row's next slot, which only a neighbour keeps: no
        // branch on the distance test, which a predictor learns on a lattice at rest but not
        // once the particles move (bench/results/cpu/neighbour_list.md).
        int k = 0;
        for_each_cell_candidate<P>(grid, x, i, load<Dim>(queries, i),
                                   [&](const int j, const bool inside) {
                                     if (k < capacity)
                                       index(i, k) = j;
                                     k += inside;
                                   });
        count(i) = k;
        most = k > most ? k : most;
        order_row_by_id(index, id, i, k < capacity ? k : capacity);
      },
      Kokkos::Max<int>(longest));
  return n > 0 ? longest : 0; // an empty range reduces to Max's identity, the lowest int
}

// The state fields that binning reorders (core/particles.hpp); x_binned is empty without a skin.
template <int Dim>
struct StateViews {
  IndexField id;
  VectorField<Dim> x, v, a, x_binned;
  ScalarField rho, m;
};

// to.f(k) = from.f(perm(k)) for every state field and k < n, in one launch (one per field
// before: six of a method-A step's 30, README.md "Benchmarks"); the binning's sort, and the
// particles a rank keeps when the decomposition is rebuilt (parallel/halo.hpp).
template <int Dim>
void permute_state(const StateViews<Dim>& from, const StateViews<Dim>& to, const IndexField& perm,
                   int n) {
  const StateViews<Dim> src = from, dst = to;
  // (a state of no particles has no binned positions to hold either way)
  if (n > 0 && (src.x_binned.extent(0) > 0) != (dst.x_binned.extent(0) > 0))
    throw std::logic_error("binning::permute_state: one state has binned positions and the "
                           "other has none");
  const bool binned = src.x_binned.extent(0) > 0;
  Kokkos::parallel_for(
      "tensio::binning::permute_state", each_particle(n), KOKKOS_LAMBDA(const int k) {
        const int i = perm(k);
        dst.id(k) = src.id(i);
        for (int d = 0; d < Dim; ++d) {
          dst.x(k, d) = src.x(i, d);
          dst.v(k, d) = src.v(i, d);
          dst.a(k, d) = src.a(i, d);
          if (binned)
            dst.x_binned(k, d) = src.x_binned(i, d);
        }
        dst.rho(k) = src.rho(i);
        dst.m(k) = src.m(i);
      });
}

// dst(k) = src(perm(k)) for a field of any rank up to 2.
template <class View>
void gather(const View& src, const View& dst, const IndexField& perm, int n) {
  static_assert(View::rank <= 2, "fields are scalars, vectors or flattened matrices");
  if constexpr (View::rank == 1) {
    Kokkos::parallel_for(
        "tensio::binning::permute", each_particle(n),
        KOKKOS_LAMBDA(const int k) { dst(k) = src(perm(k)); });
  } else {
    const int extent = static_cast<int>(src.extent(1));
    Kokkos::parallel_for(
        "tensio::binning::permute", each_particle(n), KOKKOS_LAMBDA(const int k) {
          for (int d = 0; d < extent; ++d)
            dst(k, d) = src(perm(k), d);
        });
  }
}

} // namespace tensio::binning
