#pragma once
// The binning stage: cell key per particle, a stable sort by key (a counting sort whose order
// inside each cell is the previous order, so the result is the same for any thread count), and
// the cell offsets the neighbour loops read. Integer atomics count and place particles; the
// placement order they give is then made canonical by ordering each cell by previous index, so no
// result depends on thread timing. The physics stages contain no atomics.
#include "kernels/cell_grid.hpp"
#include "kernels/neighbor_list.hpp"

namespace tensio::binning {

template <int Dim>
void cell_keys(const CellGrid<Dim>& grid, const VectorField<Dim>& x, const IndexField& key, int n) {
  Kokkos::parallel_for(
      "tensio::binning::cell_key", each_particle(n),
      KOKKOS_LAMBDA(const int i) { key(i) = grid.key(load<Dim>(x, i)); });
}

// Fills grid.cell_start (cell offsets) and perm (perm(k) = index before sorting of the k-th
// particle after sorting). count must hold grid.total + 1 entries.
template <int Dim>
void sort_by_cell(CellGrid<Dim>& grid, const IndexField& key, const IndexField& count,
                  const IndexField& perm, int n) {
  const int total = grid.total;
  const IndexField start = grid.cell_start;
  Kokkos::deep_copy(count, 0);
  Kokkos::parallel_for(
      "tensio::binning::count", each_particle(n),
      KOKKOS_LAMBDA(const int i) { Kokkos::atomic_add(&count(key(i)), 1); });
  Kokkos::parallel_scan(
      "tensio::binning::cell_offsets", Kokkos::RangePolicy<ExecSpace>(0, total + 1),
      KOKKOS_LAMBDA(const int c, int& offset, const bool final) {
        const int in_cell = c < total ? count(c) : 0;
        if (final)
          start(c) = offset;
        offset += in_cell;
      });
  Kokkos::deep_copy(count, 0);
  Kokkos::parallel_for(
      "tensio::binning::place", each_particle(n), KOKKOS_LAMBDA(const int i) {
        const int c = key(i);
        perm(start(c) + Kokkos::atomic_fetch_add(&count(c), 1)) = i;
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

// The neighbour list (neighbor_list.hpp) of n query points among the particles binned on grid
// (positions x): offsets by a scan of the counts, then the neighbours of each query in the cells'
// order. With Pairs::same_set the queries are those particles themselves. Returns the number of
// entries, so that the caller can grow list.index and call again when it is too small (then
// nothing is written to it).
template <Pairs P, int Dim>
int neighbour_list(const CellGrid<Dim>& grid, const VectorField<Dim>& x,
                   const VectorField<Dim>& queries, const NeighborList& list, int n) {
  const IndexField offsets = list.offsets;
  const IndexField index = list.index;
  Kokkos::parallel_for(
      "tensio::binning::count_neighbours", each_particle(n), KOKKOS_LAMBDA(const int i) {
        int count = 0;
        for_each_cell_neighbor<P>(grid, x, i, load<Dim>(queries, i), [&](const int) { ++count; });
        offsets(i) = count;
      });
  int entries = 0;
  Kokkos::parallel_scan(
      "tensio::binning::list_offsets", Kokkos::RangePolicy<ExecSpace>(0, n + 1),
      KOKKOS_LAMBDA(const int i, int& offset, const bool final) {
        const int count = i < n ? offsets(i) : 0;
        if (final)
          offsets(i) = offset;
        offset += count;
      },
      entries);
  if (entries > static_cast<int>(index.extent(0)))
    return entries;
  Kokkos::parallel_for(
      "tensio::binning::fill_list", each_particle(n), KOKKOS_LAMBDA(const int i) {
        int k = offsets(i);
        for_each_cell_neighbor<P>(grid, x, i, load<Dim>(queries, i),
                                  [&](const int j) { index(k++) = j; });
      });
  return entries;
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
