// largest_body (connected_body.hpp).
#include "references/connected_body.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <map>
#include <numeric>

namespace tensio {
namespace {

int root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    auto& p = parent[static_cast<std::size_t>(i)];
    p = parent[static_cast<std::size_t>(p)]; // path halving
    i = p;
  }
  return i;
}

void join(std::vector<int>& parent, int a, int b) {
  a = root(parent, a);
  b = root(parent, b);
  if (a != b)
    parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
}

} // namespace

std::vector<char> largest_body(const std::vector<double>& x, int dimension, double link,
                               const std::vector<int>& id) {
  const int count = static_cast<int>(x.size()) / dimension;
  using Cell = std::array<long, 3>;
  const auto cell_of = [&](int i) {
    Cell c{0, 0, 0};
    for (int d = 0; d < dimension; ++d)
      c[static_cast<std::size_t>(d)] =
          static_cast<long>(std::floor(x[static_cast<std::size_t>(i * dimension + d)] / link));
    return c;
  };
  std::vector<Cell> cell(static_cast<std::size_t>(count));
  std::map<Cell, std::vector<int>> cells;
  for (int i = 0; i < count; ++i)
    cells[cell[static_cast<std::size_t>(i)] = cell_of(i)].push_back(i);
  std::vector<int> parent(static_cast<std::size_t>(count));
  std::iota(parent.begin(), parent.end(), 0);
  const double link2 = link * link;
  const int reach_z = dimension == 3 ? 1 : 0;
  for (int i = 0; i < count; ++i) {
    const Cell& c = cell[static_cast<std::size_t>(i)];
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -reach_z; dz <= reach_z; ++dz) {
          const auto found = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (found == cells.end())
            continue;
          for (const int j : found->second) {
            if (j <= i) // each pair once
              continue;
            double r2 = 0.0;
            for (int d = 0; d < dimension; ++d) {
              const double e = x[static_cast<std::size_t>(i * dimension + d)] -
                               x[static_cast<std::size_t>(j * dimension + d)];
              r2 += e * e;
            }
            if (r2 < link2)
              join(parent, i, j);
          }
        }
  }
  std::vector<int> size(static_cast<std::size_t>(count), 0);
  std::vector<int> lowest(static_cast<std::size_t>(count), INT_MAX); // a body's lowest id
  for (int i = 0; i < count; ++i) {
    const auto r = static_cast<std::size_t>(root(parent, i));
    ++size[r];
    lowest[r] = std::min(lowest[r], id.empty() ? i : id[static_cast<std::size_t>(i)]);
  }
  int largest = 0; // a root (index 0 is one), so a body of one particle at least
  for (int i = 1; i < count; ++i) {
    const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(largest);
    if (size[a] > size[b] || (size[a] == size[b] && lowest[a] < lowest[b]))
      largest = i;
  }
  std::vector<char> member(static_cast<std::size_t>(count), 0);
  for (int i = 0; i < count; ++i)
    member[static_cast<std::size_t>(i)] = root(parent, i) == largest ? 1 : 0;
  return member;
}

} // namespace tensio
