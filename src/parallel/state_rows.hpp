#pragma once
// The device kernels of a rebuild of the decomposition (halo.hpp): the cell column of each
// particle, the particles per column, the rank that owns each, the selection of particles in
// index order, and whole particle states packed into rows of doubles (id, rho, m, x, v, a and,
// with a Verlet skin, the binned x) for the particles that migrate or become ghosts. Only those
// rows, and the counts per column, cross to the host.
#include "kernels/binning.hpp"
#include "kernels/cell_grid.hpp"

#include <vector>

namespace tensio::parallel::rows {

using Buffer = Kokkos::View<double*, MemSpace>;

template <int Dim>
int width(bool binned) {
  return 3 + 3 * Dim + (binned ? Dim : 0);
}

// The slabs are made of columns an eighth of a cell wide, so that they balance the particle
// count to an eighth of a cell's column, and their ghosts reach as far as whole cells would.
constexpr int columns_per_cell = 8;

// The column of a position x along x (clamped into the grid, as the cells are).
template <int Dim>
KOKKOS_INLINE_FUNCTION int column_of(const CellGrid<Dim>& grid, double x) {
  const int columns = grid.cells[0] * columns_per_cell;
  const int c =
      static_cast<int>(compat::floor((x - grid.origin[0]) * grid.inv_cell[0] * columns_per_cell));
  return c < 0 ? 0 : (c >= columns ? columns - 1 : c);
}

// column(i): the column of the binned position of particle i.
template <int Dim>
IndexField columns(const CellGrid<Dim>& grid, const VectorField<Dim>& x, int n) {
  const IndexField column = allocate<IndexField>("tensio::halo::column", n);
  Kokkos::parallel_for(
      "tensio::halo::column", each_particle(n),
      KOKKOS_LAMBDA(const int i) { column(i) = column_of(grid, x(i, 0)); });
  return column;
}

// The particles in each of the grid's columns (integer atomics, as the binning's count).
inline std::vector<long> per_column(const IndexField& column, int n, int columns) {
  Kokkos::View<long*, MemSpace> count("tensio::halo::per_column", columns);
  Kokkos::parallel_for(
      "tensio::halo::count_columns", each_particle(n),
      KOKKOS_LAMBDA(const int i) { Kokkos::atomic_add(&count(column(i)), 1L); });
  const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), count);
  return std::vector<long>(host.data(), host.data() + columns);
}

// owner(i): the rank whose slab holds particle i's column, first(r) the slabs' first columns
// (Slabs::owner on the device: the last rank whose slab starts at or before the column).
inline IndexField owners(const IndexField& column, const std::vector<int>& first_columns, int n) {
  const int ranks = static_cast<int>(first_columns.size()) - 1;
  const IndexField first = allocate<IndexField>("tensio::halo::first_column", ranks + 1);
  Kokkos::deep_copy(
      first, Kokkos::View<const int*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>>(
                 first_columns.data(), first_columns.size()));
  const IndexField owner = allocate<IndexField>("tensio::halo::owner", n);
  Kokkos::parallel_for(
      "tensio::halo::owner", each_particle(n), KOKKOS_LAMBDA(const int i) {
        const int c = column(i);
        int lo = 0, hi = ranks; // first(lo) <= c < first(hi)
        while (hi - lo > 1) {
          const int mid = (lo + hi) / 2;
          if (first(mid) <= c)
            lo = mid;
          else
            hi = mid;
        }
        owner(i) = lo;
      });
  return owner;
}

// Whether particle i's value equals (or, with equal = false, differs from) a rank.
struct OwnedBy {
  IndexField owner;
  int rank;
  bool equal;
  KOKKOS_INLINE_FUNCTION bool operator()(int i) const { return (owner(i) == rank) == equal; }
};

// Whether particle i lies within `depth` columns of the edges of the slab [begin, end): a ghost
// of some other rank.
struct NearEdges {
  IndexField column;
  int begin, end, depth;
  KOKKOS_INLINE_FUNCTION bool operator()(int i) const {
    return column(i) < begin + depth || column(i) >= end - depth;
  }
};

// The particles of [0, n) for which chosen(i) holds, in index order.
template <class Chosen>
IndexField select(const char* label, int n, const Chosen& chosen) {
  int count = 0;
  Kokkos::parallel_reduce(
      label, each_particle(n), KOKKOS_LAMBDA(const int i, int& c) { c += chosen(i) ? 1 : 0; },
      count);
  const IndexField index = allocate<IndexField>(label, count);
  Kokkos::parallel_scan(
      label, each_particle(n), KOKKOS_LAMBDA(const int i, int& k, const bool final) {
        if (chosen(i)) {
          if (final)
            index(k) = i;
          ++k;
        }
      });
  return index;
}

// rows(k, :) = the state of particle index(k).
template <int Dim>
Buffer pack(const binning::StateViews<Dim>& s, bool binned, const IndexField& index) {
  const int n = static_cast<int>(index.extent(0)), w = width<Dim>(binned);
  const Buffer rows(Kokkos::view_alloc(Kokkos::WithoutInitializing, "tensio::halo::rows"),
                    static_cast<std::size_t>(n) * w);
  Kokkos::parallel_for(
      "tensio::halo::pack_state", each_particle(n), KOKKOS_LAMBDA(const int k) {
        const int i = index(k);
        double* row = &rows(static_cast<std::size_t>(k) * w);
        row[0] = s.id(i);
        row[1] = s.rho(i);
        row[2] = s.m(i);
        for (int d = 0; d < Dim; ++d) {
          row[3 + d] = s.x(i, d);
          row[3 + Dim + d] = s.v(i, d);
          row[3 + 2 * Dim + d] = s.a(i, d);
          if (binned)
            row[3 + 3 * Dim + d] = s.x_binned(i, d);
        }
      });
  return rows;
}

// The state of particle offset + k = rows(k, :), for the count rows of a host buffer.
template <int Dim>
void unpack(const std::vector<double>& host_rows, const binning::StateViews<Dim>& s, bool binned,
            int offset) {
  const int w = width<Dim>(binned), n = static_cast<int>(host_rows.size()) / w;
  if (n == 0)
    return;
  const Buffer rows(Kokkos::view_alloc(Kokkos::WithoutInitializing, "tensio::halo::rows"),
                    host_rows.size());
  Kokkos::deep_copy(
      rows, Kokkos::View<const double*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>>(
                host_rows.data(), host_rows.size()));
  Kokkos::parallel_for(
      "tensio::halo::unpack_state", each_particle(n), KOKKOS_LAMBDA(const int k) {
        const int i = offset + k;
        const double* row = &rows(static_cast<std::size_t>(k) * w);
        s.id(i) = static_cast<int>(row[0]);
        s.rho(i) = row[1];
        s.m(i) = row[2];
        for (int d = 0; d < Dim; ++d) {
          s.x(i, d) = row[3 + d];
          s.v(i, d) = row[3 + Dim + d];
          s.a(i, d) = row[3 + 2 * Dim + d];
          if (binned)
            s.x_binned(i, d) = row[3 + 3 * Dim + d];
        }
      });
}

// A host copy of a device buffer.
inline std::vector<double> to_host(const Buffer& rows) {
  const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rows);
  return std::vector<double>(host.data(), host.data() + host.extent(0));
}

} // namespace tensio::parallel::rows
