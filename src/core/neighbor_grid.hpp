#pragma once
// The binning stage on the host side: owns the cell grid over the domain and the index buffers,
// sorts the particles by cell (permuting every state field) and builds their neighbour list,
// which the neighbour loops read. With a Verlet skin the cells and the list reach r_c + skin, and
// both are made from the particles' binned positions (Particles::binned), the positions the list
// holds for as long as it serves.
#include "core/grid_size.hpp"
#include "core/neighbor_list_storage.hpp"
#include "core/particles.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tensio {

template <int Dim>
class NeighborGrid {
public:
  // Cells of size >= cutoff + skin covering [lo, hi], for lists of the pairs within cutoff
  // + skin. Throws if the grid would be unreasonably large.
  NeighborGrid(const Vec<Dim>& lo, const Vec<Dim>& hi, double cutoff, double skin = 0.0) {
    const double reach = cutoff + skin;
    grid_.origin = lo;
    grid_.reach_squared = reach * reach;
    grid_.cutoff_squared = cutoff * cutoff;
    double total = 1.0;
    for (int d = 0; d < Dim; ++d) {
      const double extent = hi[d] - lo[d];
      const double cells = grid_cells_along(extent, reach);
      total *= cells;
      grid_.cells[d] = static_cast<int>(std::min(cells, 2.0e9));
      grid_.inv_cell[d] = grid_.cells[d] / extent;
    }
    if (total > max_cells)
      throw std::runtime_error("the domain holds " + std::to_string(total) +
                               " cells of size r_c + skin (at most " + std::to_string(max_cells) +
                               "): make the domain smaller");
    grid_.total = static_cast<int>(total);
    grid_.cell_start = allocate<IndexField>("tensio::binning::cell_start", grid_.total + 1);
    count_ = zeroed_counts(grid_.total + 1);
  }

  static constexpr double max_cells = max_grid_cells;

  // Sorts the particles by the cells of their binned positions, stably, sets the cell offsets
  // and builds the neighbour list from those positions. On a rank with ghosts (particles.owned <
  // particles.n) the owned particles stay first: the list's rows are theirs, and its neighbours
  // are owned and ghost particles.
  void bin(Particles<Dim>& particles) {
    const int n = particles.n;
    set_parts(particles.owned < n ? 2 : 1);
    if (static_cast<int>(key_.extent(0)) != n) {
      key_ = allocate<IndexField>("tensio::binning::key", n);
      perm_ = allocate<IndexField>("tensio::binning::perm", n);
    }
    binning::sort_by_cell(grid_, particles.binned(), key_, count_, perm_, n, particles.owned);
    particles.permute_state(perm_);
    list_.template build<Pairs::same_set>(grid_, particles.binned(), particles.binned(),
                                          particles.id, particles.owned);
  }

  // Sorts a set of positions by cell (particles with nothing but a position, such as walls).
  void bin(VectorField<Dim>& x, int n) {
    if (static_cast<int>(key_.extent(0)) != n) {
      key_ = allocate<IndexField>("tensio::binning::key", n);
      perm_ = allocate<IndexField>("tensio::binning::perm", n);
    }
    set_parts(1);
    binning::sort_by_cell(grid_, x, key_, count_, perm_, n, n);
    auto sorted = allocate<VectorField<Dim>>(x.label().c_str(), n);
    binning::gather(x, sorted, perm_, n);
    x = sorted;
  }

  const CellGrid<Dim>& grid() const { return grid_; }
  // The neighbours of each particle, as the last bin(particles) left them.
  const NeighborList& neighbors() const { return list_.list(); }
  // perm(k): the index before the last bin() of the particle now at k.
  const IndexField& permutation() const { return perm_; }

private:
  // the owned particles alone, or owned then ghosts: the offsets of each part's cells
  void set_parts(int parts) {
    if (grid_.parts == parts)
      return;
    grid_.parts = parts;
    grid_.cell_start = allocate<IndexField>("tensio::binning::cell_start", parts * grid_.total + 1);
    count_ = zeroed_counts(parts * grid_.total + 1);
  }

  // the cells' counts of the sort, zero between binnings (binning::sort_by_cell)
  static IndexField zeroed_counts(int cells) { return IndexField("tensio::binning::count", cells); }

  CellGrid<Dim> grid_;
  IndexField key_, count_, perm_;
  NeighborListStorage<Dim> list_{"neighbours"};
};

} // namespace tensio
