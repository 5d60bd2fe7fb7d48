#pragma once
// The decomposition: slabs of whole columns along x (an eighth of a neighbour cell wide,
// state_rows.hpp), one per rank, balanced by particle count when the load has drifted past a
// threshold (rebalance). The cells are at least r_c + skin
// wide, so a particle's neighbours lie within eight columns of its own: a rank needs, of every
// other rank, the particles of the eight columns beside its own slab (its ghosts).
#include <vector>

namespace tensio::parallel {

struct Slabs {
  // rank r owns the columns [first[r], first[r + 1]); first.front() = 0, first.back() = columns
  std::vector<int> first;

  int ranks() const { return static_cast<int>(first.size()) - 1; }
  int begin(int r) const { return first[r]; }
  int end(int r) const { return first[r + 1]; }
  bool empty(int r) const { return first[r] == first[r + 1]; }
  // The rank whose slab holds the column.
  int owner(int column) const;
};

// Slabs over the columns whose particle counts are per_column: rank r's slab starts at the first
// column before which at least r / ranks of the particles lie (exact integer arithmetic, so every
// rank computes the same slabs).
Slabs balance_slabs(const std::vector<long>& per_column, int ranks);

// The most particles any rank owns over the mean, less one (0 for none).
double imbalance(const Slabs& slabs, const std::vector<long>& per_column);

// How far the imbalance of the current slabs may exceed that of balanced ones before the slabs
// are moved: a move migrates every particle between the old edges and the new, so slabs that
// are within 5 % of the best balance stay.
constexpr double rebalance_threshold = 0.05;

// The current slabs, or balanced ones where the current are not slabs of these columns and ranks
// or their imbalance exceeds the balanced slabs' by more than the threshold; moved says which.
Slabs rebalance(const Slabs& current, const std::vector<long>& per_column, int ranks, bool& moved,
                double threshold = rebalance_threshold);

} // namespace tensio::parallel
