#include "parallel/slabs.hpp"

#include <algorithm>
#include <stdexcept>

namespace tensio::parallel {

int Slabs::owner(int column) const {
  // the last rank whose slab starts at or before the column: empty slabs start where the next
  // one does, so they own nothing
  const auto after = std::upper_bound(first.begin(), first.end() - 1, column);
  return static_cast<int>(after - first.begin()) - 1;
}

Slabs balance_slabs(const std::vector<long>& per_column, int ranks) {
  if (ranks < 1)
    throw std::invalid_argument("balance_slabs: at least one rank");
  const int columns = static_cast<int>(per_column.size());
  long total = 0;
  for (long c : per_column)
    total += c;
  Slabs s;
  s.first.assign(static_cast<std::size_t>(ranks) + 1, columns);
  s.first[0] = 0;
  long before = 0; // particles in the columns before c
  int c = 0;
  for (int r = 1; r < ranks; ++r) {
    while (c < columns && before * ranks < static_cast<long>(r) * total)
      before += per_column[c++];
    s.first[r] = total == 0 ? columns : c;
  }
  return s;
}

double imbalance(const Slabs& slabs, const std::vector<long>& per_column) {
  long total = 0, most = 0;
  for (int r = 0; r < slabs.ranks(); ++r) {
    long mine = 0;
    for (int c = slabs.begin(r); c < slabs.end(r); ++c)
      mine += per_column[c];
    total += mine;
    most = std::max(most, mine);
  }
  return total == 0 ? 0.0
                    : static_cast<double>(most) * slabs.ranks() / static_cast<double>(total) - 1.0;
}

Slabs rebalance(const Slabs& current, const std::vector<long>& per_column, int ranks, bool& moved,
                double threshold) {
  const Slabs balanced = balance_slabs(per_column, ranks);
  moved = current.ranks() != ranks || current.first.back() != static_cast<int>(per_column.size()) ||
          imbalance(current, per_column) > imbalance(balanced, per_column) + threshold;
  return moved ? balanced : current;
}

} // namespace tensio::parallel
