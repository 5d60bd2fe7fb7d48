#pragma once
// The neighbour search: a uniform grid of cells of size >= r_c + skin over the domain. Particles
// are sorted by cell (see binning.hpp), so the particles of one cell, and of a row of adjacent
// cells, are contiguous: a search visits 3^(Dim-1) contiguous ranges. Only the binning stage
// searches cells, to build the neighbour lists (neighbor_list.hpp) that the many neighbour loops of
// a step read, so that none of them tests the two in three candidates that lie outside the support.
#include "kernels/fields.hpp"
#include "kernels/vec.hpp"

namespace tensio {

template <int Dim>
struct CellGrid {
  Vec<Dim> origin{};
  Vec<Dim> inv_cell{};         // per dimension: cells[d] / extent[d], at most 1 / (r_c + skin)
  double reach_squared = 0.0;  // (r_c + skin)^2: the search's radius, squared
  double cutoff_squared = 0.0; // r_c^2: the radius of the pairs the lists hand to the loops
  int cells[Dim] = {};
  int total = 0;
  // 1, or 2 on a rank with ghosts (parallel/halo.hpp): the owned particles sorted by cell, then
  // the ghosts sorted by cell, whose cell c has the offsets of cell total + c
  int parts = 1;
  IndexField cell_start; // parts * total + 1 offsets into the sorted particle order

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

// Whether a search is for the particles of the grid's own set (which leaves out the particle
// itself) or for points of another set (wall particles looking for liquid, or the reverse).
enum class Pairs { same_set, other_set };

// Calls f(j, inside) for every particle j of the grid in the cells adjacent to xi, in a fixed
// order (cell by cell, then by sorted index; on a rank with ghosts, the owned particles' cells
// and then the ghosts'), with inside = |xi - r_j| < r_c + skin (and, with
// Pairs::same_set, where xi is the grid's particle i, j != i). Branch-free for the caller: about
// two in three candidates are outside, in no order a branch predictor can learn.
template <Pairs P, int Dim, class X, class F>
KOKKOS_INLINE_FUNCTION void for_each_cell_candidate(const CellGrid<Dim>& grid, const X& x, int i,
                                                    const Vec<Dim>& xi, F&& f) {
  int c[Dim];
  for (int d = 0; d < Dim; ++d)
    c[d] = grid.coordinate(xi[d], d);
  const int x_lo = c[0] > 0 ? c[0] - 1 : 0;
  const int x_hi = c[0] + 1 < grid.cells[0] ? c[0] + 1 : grid.cells[0] - 1;
  // locals, which the stores of the callback cannot alias
  const double reach_squared = grid.reach_squared;
  const int cells_x = grid.cells[0], cells_y = grid.cells[1];
  const int cells_z = Dim == 3 ? grid.cells[Dim - 1] : 1;
  constexpr int rows = Dim == 2 ? 3 : 9;
  for (int row = 0; row < rows; ++row) {
    const int cy = c[1] + row % 3 - 1;
    if (cy < 0 || cy >= cells_y)
      continue;
    int base = cy;
    if constexpr (Dim == 3) {
      const int cz = c[Dim - 1] + row / 3 - 1;
      if (cz < 0 || cz >= cells_z)
        continue;
      base = cz * cells_y + cy;
    }
    base *= cells_x;
    for (int part = 0; part < grid.parts; ++part) {
      const int first = part * grid.total + base;
      const int begin = grid.cell_start(first + x_lo);
      const int end = grid.cell_start(first + x_hi + 1);
      for (int j = begin; j < end; ++j) {
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          const double r = xi[d] - x(j, d);
          r2 += r * r;
        }
        f(j, r2 < reach_squared && (P == Pairs::other_set || j != i));
      }
    }
  }
}

} // namespace tensio
