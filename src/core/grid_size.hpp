#pragma once
// The cells of the neighbour grid along one axis: as many cells of size >= r_c as fit in the
// extent (at least one). Shared by the grid (core/neighbor_grid.hpp) and the budget that sizes it
// before anything is allocated (core/budget.hpp).
#include <algorithm>
#include <cmath>

namespace tensio {

inline double grid_cells_along(double extent, double cutoff) {
  // a relative margin keeps rounding from making a cell smaller than the cutoff
  return std::max(1.0, std::floor(extent / (cutoff * (1.0 + 1e-12))));
}

// The most cells a grid may have: its two offset arrays then take 1.6 GB.
constexpr double max_grid_cells = 2.0e8;

} // namespace tensio
