#pragma once
// The uniform grid of cells of size >= r_c that neighbour loops walk. Particles are sorted by
// cell (see binning.hpp), so the particles of one cell, and of a row of adjacent cells, are
// contiguous: a neighbour loop visits 3^(Dim-1) contiguous ranges.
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

// Calls f(j, r_ij, |r_ij|) for every particle j != i with |r_i - r_j| < r_c, in a fixed order
// (cell by cell, then by sorted index): a gather, so each i sums its terms in the same order on
// every backend and for every thread count.
template <int Dim, class X, class F>
KOKKOS_INLINE_FUNCTION void for_each_neighbor(const CellGrid<Dim>& grid, const X& x, int i,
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

} // namespace tensio
