#pragma once
// A neighbour list's Views, rebuilt at each binning (kernels/binning.hpp): the counts follow the
// number of particles, and the rows' capacity grows to an eighth more than the longest row when
// one outgrows it, so that the index is not reallocated at every step.
#include "kernels/binning.hpp"

#include <limits>
#include <string>

namespace tensio {

template <int Dim>
class NeighborListStorage {
public:
  // name: the Views' labels are tensio::binning::<name>_count and _index
  explicit NeighborListStorage(std::string name) : name_(std::move(name)) {}

  // The neighbours among the particles binned on grid (positions x, ids id) of n query points:
  // those within the grid's reach r_c + skin, of which the loops take those within r_c (with a
  // skin), each row in the order of their ids.
  template <Pairs P>
  const NeighborList& build(const CellGrid<Dim>& grid, const VectorField<Dim>& x,
                            const VectorField<Dim>& queries, const IndexField& id, int n) {
    if (static_cast<int>(list_.count.extent(0)) != n)
      list_.count = allocate<IndexField>(label("_count").c_str(), n);
    const int capacity = static_cast<int>(list_.index.extent(1));
    if (static_cast<int>(list_.index.extent(0)) != n)
      reallocate_index(n, capacity);
    // without a skin every entry was within r_c when the list was built: the loops take them
    // all, as they did before there was a skin
    list_.cutoff_squared = grid.reach_squared > grid.cutoff_squared
                               ? grid.cutoff_squared
                               : std::numeric_limits<double>::infinity();
    const int longest = binning::neighbour_list<P>(grid, x, queries, id, list_, n);
    if (longest > capacity) {
      reallocate_index(n, longest + longest / 8 + 1);
      binning::neighbour_list<P>(grid, x, queries, id, list_, n);
    }
    return list_;
  }

  const NeighborList& list() const { return list_; }

private:
  std::string label(const char* part) const { return "tensio::binning::" + name_ + part; }

  // n rows of `capacity` entries; the old index is released first, so that the two never
  // coexist
  void reallocate_index(int n, int capacity) {
    list_.index = NeighborIndex();
    list_.index = NeighborIndex(Kokkos::view_alloc(Kokkos::WithoutInitializing, label("_index")), n,
                                capacity);
  }

  std::string name_;
  NeighborList list_;
};

} // namespace tensio
