#pragma once
// The neighbour search: a uniform grid of cells of size >= r_c over the domain and, for the
// particles binned on it, a neighbour list. Particles are sorted by cell (see binning.hpp), so
// the particles of one cell, and of a row of adjacent cells, are contiguous: a search visits
// 3^(Dim-1) contiguous ranges. The list (built once per binning, in that same order) keeps, for
// each particle, the neighbours within r_c, so that the many neighbour loops of a step do not
// each test the two in three candidates of the cells that lie outside the support.
#include "kernels/fields.hpp"
#include "kernels/vec.hpp"

namespace tensio {

template <int Dim>
struct CellGrid {
  Vec<Dim> origin{};
  Vec<Dim> inv_cell{};         // per dimension: cells[d] / extent[d], at most 1 / r_c
  double cutoff_squared = 0.0; // r_c^2
  int cells[Dim] = {};
  int total = 0;         // 0: an empty grid (no walls)
  IndexField cell_start; // total + 1 offsets into the sorted particle order
  IndexField list_start; // n + 1 offsets into list, or empty: search the cells
  IndexField list;       // the neighbours of particle i at list_start(i) .. list_start(i + 1)

  // The cell coordinate of position x along d, clamped into the grid (the state check stops a
  // run whose particles leave the domain, so clamping never hides a lost particle).
  KOKKOS_INLINE_FUNCTION int coordinate(double x, int d) const {
    const int c = static_cast<int>(compat::floor((x - origin[d]) * inv_cell[d]));
    return c < 0 ? 0 : (c >= cells[d] ? cells[d] - 1 : c);
  }
  KOKKOS_INLINE_FUNCTION int key(const Vec<Dim>& x) const {
    int k = 0;
    for (int d = Dim - 1; d >= 0; --d)
      k = k * cells[d] + coordinate(x[d], d);
    return k;
  }
};

// Calls f(j, r_ij, |r_ij|) for every particle j != i within the cells adjacent to xi with
// |xi - r_j| < r_c, in a fixed order (cell by cell, then by sorted index). i = -1 for a point that
// is not one of the grid's particles (a wall particle looking for liquid neighbours).
template <int Dim, class X, class F>
KOKKOS_INLINE_FUNCTION void for_each_cell_neighbor(const CellGrid<Dim>& grid, const X& x, int i,
                                                   const Vec<Dim>& xi, F&& f) {
  int c[Dim];
  for (int d = 0; d < Dim; ++d)
    c[d] = grid.coordinate(xi[d], d);
  const int x_lo = c[0] > 0 ? c[0] - 1 : 0;
  const int x_hi = c[0] + 1 < grid.cells[0] ? c[0] + 1 : grid.cells[0] - 1;
  constexpr int rows = Dim == 2 ? 3 : 9;
  for (int row = 0; row < rows; ++row) {
    const int cy = c[1] + row % 3 - 1;
    if (cy < 0 || cy >= grid.cells[1])
      continue;
    int base = cy;
    if constexpr (Dim == 3) {
      const int cz = c[2] + row / 3 - 1;
      if (cz < 0 || cz >= grid.cells[2])
        continue;
      base = cz * grid.cells[1] + cy;
    }
    base *= grid.cells[0];
    const int begin = grid.cell_start(base + x_lo);
    const int end = grid.cell_start(base + x_hi + 1);
    for (int j = begin; j < end; ++j) {
      if (j == i)
        continue;
      Vec<Dim> rij;
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        rij[d] = xi[d] - x(j, d);
        r2 += rij[d] * rij[d];
      }
      if (r2 < grid.cutoff_squared)
        f(j, rij, compat::sqrt(r2));
    }
  }
}

// Calls f(j, r_ij, |r_ij|) for every neighbour j != i of particle i (or of the point xi when
// i = -1) with |r_i - r_j| < r_c, in a fixed order: the list's, which is the cells' order. A
// gather, so each i sums its terms in the same order on every backend and for every thread count.
template <int Dim, class X, class F>
KOKKOS_INLINE_FUNCTION void for_each_neighbor(const CellGrid<Dim>& grid, const X& x, int i,
                                              const Vec<Dim>& xi, F&& f) {
  if (i < 0 || grid.list_start.data() == nullptr) {
    for_each_cell_neighbor(grid, x, i, xi, f);
    return;
  }
  const int end = grid.list_start(i + 1);
  for (int k = grid.list_start(i); k < end; ++k) {
    const int j = grid.list(k);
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
