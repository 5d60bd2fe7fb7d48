// The neighbour lists equal brute force (random and lattice layouts, particles exactly on cell
// faces, 2D and 3D; within one set and between two, as between the liquid and the walls; with a
// Verlet skin, after the particles have moved), each row in the order of the neighbours' ids
// whatever the particles' order in memory, and binning permutes every state field consistently.
#include "core/host_fields.hpp"
#include "core/neighbor_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

namespace {

using namespace tensio;

template <int Dim>
Particles<Dim> make_particles(const std::vector<double>& positions) {
  Particles<Dim> p;
  const int n = static_cast<int>(positions.size()) / Dim;
  p.allocate_state(n);
  HostField x{"x", Dim, false, positions, {}};
  from_host(x, p.x);
  const auto id = p.id;
  const auto v = p.v;
  const auto a = p.a;
  const auto rho = p.rho;
  const auto m = p.m;
  Kokkos::parallel_for(
      "test::fill", each_particle(n), KOKKOS_LAMBDA(const int i) {
        id(i) = i;
        rho(i) = 1000.0 + i;
        m(i) = 2.0 * i + 1.0;
        for (int d = 0; d < Dim; ++d) {
          v(i, d) = 10.0 * i + d;
          a(i, d) = -3.0 * i - d;
        }
      });
  return p;
}

// Every neighbour of every particle, by id, as found by the cell grid.
template <int Dim>
std::vector<std::set<int>> grid_neighbors(const NeighborGrid<Dim>& g, const Particles<Dim>& p) {
  constexpr int most = 512;
  Kokkos::View<int**, MemSpace> found("found", p.n, most);
  Kokkos::View<int*, MemSpace> count("count", p.n);
  const auto neighbors = g.neighbors();
  const auto x = p.x;
  const auto id = p.id;
  Kokkos::parallel_for(
      "test::neighbors", each_particle(p.n), KOKKOS_LAMBDA(const int i) {
        int c = 0;
        for_each_neighbor(neighbors, x, i, load<Dim>(x, i),
                          [&](const int j, const Vec<Dim>&, double) {
                            if (c < most)
                              found(i, c) = id(j);
                            ++c;
                          });
        count(i) = c;
      });
  const auto found_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), found);
  const auto count_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), count);
  const auto id_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.id);
  std::vector<std::set<int>> result(p.n);
  for (int i = 0; i < p.n; ++i) {
    EXPECT_LE(count_h(i), most);
    for (int k = 0; k < std::min(count_h(i), most); ++k)
      result[id_h(i)].insert(found_h(i, k));
  }
  return result;
}

template <int Dim>
void expect_brute_force(const std::vector<double>& x, double lo, double hi, double cutoff) {
  Particles<Dim> p = make_particles<Dim>(x);
  Vec<Dim> vlo, vhi;
  for (int d = 0; d < Dim; ++d) {
    vlo[d] = lo;
    vhi[d] = hi;
  }
  NeighborGrid<Dim> grid(vlo, vhi, cutoff);
  grid.bin(p);
  const auto found = grid_neighbors(grid, p);
  const int n = p.n;
  long pairs = 0;
  for (int i = 0; i < n; ++i) {
    std::set<int> expected;
    for (int j = 0; j < n; ++j) {
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d)
        r2 += (x[i * Dim + d] - x[j * Dim + d]) * (x[i * Dim + d] - x[j * Dim + d]);
      if (j != i && r2 < cutoff * cutoff)
        expected.insert(j);
    }
    pairs += static_cast<long>(expected.size());
    ASSERT_EQ(found[i], expected) << "particle " << i;
  }
  EXPECT_GT(pairs, 0);
}

template <int Dim>
std::vector<double> random_layout(int n, double lo, double hi, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> x(static_cast<std::size_t>(n) * Dim);
  for (auto& c : x)
    c = u(gen);
  return x;
}

// A lattice of spacing `spacing` from the origin, per_side particles along each axis.
template <int Dim>
std::vector<double> lattice(double spacing, int per_side) {
  std::vector<double> x;
  const int total = Dim == 2 ? per_side * per_side : per_side * per_side * per_side;
  for (int k = 0; k < total; ++k) {
    int rest = k;
    for (int d = 0; d < Dim; ++d) {
      x.push_back((rest % per_side) * spacing);
      rest /= per_side;
    }
  }
  return x;
}

TEST(NeighborSearch, RandomLayout2D) {
  expect_brute_force<2>(random_layout<2>(1500, 0.0, 1.0, 7), 0.0, 1.0, 0.061);
}
TEST(NeighborSearch, RandomLayout3D) {
  expect_brute_force<3>(random_layout<3>(1500, -1.0, 1.0, 11), -1.0, 1.0, 0.23);
}
// Domain [0, 1] with r_c = 0.0999 gives 10 cells of 0.1: a lattice of spacing 0.025 puts every
// fourth row of particles exactly on a cell face (and on the domain's lower faces).
TEST(NeighborSearch, LatticeOnCellFaces2D) {
  expect_brute_force<2>(lattice<2>(0.025, 40), 0.0, 1.0, 0.0999);
}
TEST(NeighborSearch, LatticeOnCellFaces3D) {
  expect_brute_force<3>(lattice<3>(0.025, 16), 0.0, 1.0, 0.0999);
}
// Spacing 0.125 and r_c = 0.25, both exact in binary: many pairs lie exactly at r = r_c, which
// is outside the support (r < r_c) for the grid as for brute force.
TEST(NeighborSearch, PairsExactlyAtTheCutoff2D) {
  expect_brute_force<2>(lattice<2>(0.125, 30), 0.0, 4.0, 0.25);
}
TEST(NeighborSearch, PairsExactlyAtTheCutoff3D) {
  expect_brute_force<3>(lattice<3>(0.125, 12), 0.0, 2.0, 0.25);
}

// The list between two sets (queries against points binned on a grid, as the walls' lists)
// equals brute force, in the same order; rebuilt with twice the cutoff, its rows outgrow their
// capacity, which widens, and the list again equals brute force.
// Each particle's row, as the ids of its neighbours in the loops' order, by the particle's id.
template <int Dim>
std::vector<std::vector<int>> grid_rows(const NeighborGrid<Dim>& g, const Particles<Dim>& p) {
  const NeighborList list = g.neighbors();
  const auto count = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.count);
  const auto index = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.index);
  const auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.id);
  std::vector<std::vector<int>> rows(p.n);
  for (int i = 0; i < p.n; ++i)
    for (int k = 0; k < count(i); ++k)
      rows[id(i)].push_back(id(index(i, k)));
  return rows;
}

// The rows are in the order of the neighbours' ids, so the sums over them do not depend on the
// order of the particles in memory: the same particles loaded in the reverse order (each keeping
// its id) give every particle the same row.
template <int Dim>
void expect_rows_in_id_order(unsigned seed, double cutoff) {
  const int n = 1200;
  const std::vector<double> x = random_layout<Dim>(n, 0.0, 1.0, seed);
  std::vector<double> reversed(x.size());
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < Dim; ++d)
      reversed[(n - 1 - i) * Dim + d] = x[i * Dim + d];
  Vec<Dim> lo, hi;
  for (int d = 0; d < Dim; ++d) {
    lo[d] = 0.0;
    hi[d] = 1.0;
  }
  Particles<Dim> forward = make_particles<Dim>(x);
  Particles<Dim> backward = make_particles<Dim>(reversed);
  const auto id = backward.id;
  Kokkos::parallel_for(
      "test::reverse_ids", each_particle(n), KOKKOS_LAMBDA(const int i) { id(i) = n - 1 - i; });
  NeighborGrid<Dim> grid_f(lo, hi, cutoff), grid_b(lo, hi, cutoff);
  grid_f.bin(forward);
  grid_b.bin(backward);
  const auto rows = grid_rows(grid_f, forward);
  long pairs = 0;
  for (int i = 0; i < n; ++i) {
    ASSERT_TRUE(std::is_sorted(rows[i].begin(), rows[i].end())) << "particle " << i;
    pairs += static_cast<long>(rows[i].size());
  }
  EXPECT_GT(pairs, 10 * n);
  EXPECT_EQ(grid_rows(grid_b, backward), rows);
}

TEST(NeighborSearch, RowsInTheOrderOfTheIds2D) {
  expect_rows_in_id_order<2>(5, 0.061);
}
TEST(NeighborSearch, RowsInTheOrderOfTheIds3D) {
  expect_rows_in_id_order<3>(9, 0.17);
}

// On a rank of a run on several (src/parallel/halo.hpp) the owned particles come first and the
// ghosts after them: the binning keeps them apart (the owned sorted by cell, then the ghosts),
// the list has rows for the owned particles only, and each row is the row that particle has
// among all the particles, ghosts included, in the same order of ids.
template <int Dim>
void expect_owned_rows_reach_the_ghosts(unsigned seed, double cutoff) {
  const int n = 1500;
  const std::vector<double> x = random_layout<Dim>(n, 0.0, 1.0, seed);
  Vec<Dim> lo, hi;
  for (int d = 0; d < Dim; ++d) {
    lo[d] = 0.0;
    hi[d] = 1.0;
  }
  Particles<Dim> all = make_particles<Dim>(x);
  NeighborGrid<Dim> grid_all(lo, hi, cutoff);
  grid_all.bin(all);
  const auto rows = grid_rows(grid_all, all);
  // this rank's slab: x < 0.5; its ghosts: within two cutoffs beyond (more than the rows need)
  std::vector<double> owned_then_ghosts;
  std::vector<int> ids, ghost_ids;
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < n; ++i) {
      const double xi = x[i * Dim];
      const bool owned = xi < 0.5, ghost = !owned && xi < 0.5 + 2 * cutoff;
      if ((pass == 0 && owned) || (pass == 1 && ghost)) {
        owned_then_ghosts.insert(owned_then_ghosts.end(), x.begin() + i * Dim,
                                 x.begin() + (i + 1) * Dim);
        ids.push_back(i);
        if (ghost)
          ghost_ids.push_back(i);
      }
    }
  const int count = static_cast<int>(ids.size());
  const int owned = count - static_cast<int>(ghost_ids.size());
  Particles<Dim> rank = make_particles<Dim>(owned_then_ghosts);
  from_host(HostField{"id", 1, true, {}, ids}, rank.id);
  rank.owned = owned;
  NeighborGrid<Dim> grid(lo, hi, cutoff);
  grid.bin(rank);
  const NeighborList list = grid.neighbors();
  ASSERT_EQ(static_cast<int>(list.count.extent(0)), owned);
  const auto count_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.count);
  const auto index = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.index);
  const auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rank.id);
  std::vector<int> after(ghost_ids.size());
  for (int k = owned; k < count; ++k)
    after[k - owned] = id(k);
  std::sort(after.begin(), after.end());
  EXPECT_EQ(after, ghost_ids) << "the ghosts stay after the owned particles";
  long ghost_neighbours = 0;
  for (int i = 0; i < owned; ++i) {
    std::vector<int> row;
    for (int k = 0; k < count_h(i); ++k) {
      row.push_back(id(index(i, k)));
      ghost_neighbours += index(i, k) >= owned ? 1 : 0;
    }
    ASSERT_EQ(row, rows[id(i)]) << "particle " << id(i);
  }
  EXPECT_GT(ghost_neighbours, 0);
}

TEST(NeighborSearch, OwnedRowsReachTheGhosts2D) {
  expect_owned_rows_reach_the_ghosts<2>(13, 0.061);
}
TEST(NeighborSearch, OwnedRowsReachTheGhosts3D) {
  expect_owned_rows_reach_the_ghosts<3>(17, 0.17);
}

template <int Dim>
void expect_brute_force_between(unsigned seed, double cutoff) {
  const int points = 900, queries = 700;
  Vec<Dim> lo, hi;
  for (int d = 0; d < Dim; ++d) {
    lo[d] = 0.0;
    hi[d] = 1.0;
  }
  auto x = allocate<VectorField<Dim>>("points", points);
  from_host(HostField{"points", Dim, false, random_layout<Dim>(points, 0.0, 1.0, seed), {}}, x);
  const std::vector<double> q = random_layout<Dim>(queries, 0.0, 1.0, seed + 1);
  auto xq = allocate<VectorField<Dim>>("queries", queries);
  from_host(HostField{"queries", Dim, false, q, {}}, xq);
  NeighborListStorage<Dim> storage("between");
  // ids in the sorted order, so that a row in the ids' order ascends in the sorted index
  const auto id = allocate<IndexField>("ids", points);
  Kokkos::parallel_for(
      "test::ids", each_particle(points), KOKKOS_LAMBDA(const int j) { id(j) = j; });
  // a build with `radius` equals brute force; capacity: its rows'
  const auto expect_list = [&](double radius, int& capacity) {
    NeighborGrid<Dim> grid(lo, hi, radius);
    grid.bin(x, points); // x is now sorted by cell
    const NeighborList list =
        storage.template build<Pairs::other_set>(grid.grid(), x, xq, id, queries);
    const auto count = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.count);
    const auto index = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.index);
    const std::vector<double> sorted = to_host("points", x).real;
    long pairs = 0;
    int longest = 0;
    for (int i = 0; i < queries; ++i) {
      std::vector<int> expected;
      for (int j = 0; j < points; ++j) {
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          const double r = q[i * Dim + d] - sorted[j * Dim + d];
          r2 += r * r;
        }
        if (r2 < radius * radius)
          expected.push_back(j);
      }
      // the rows of cells are visited in ascending order of their first cell, and the points
      // are sorted by cell: the list ascends in the sorted index, as brute force does
      ASSERT_LE(count(i), static_cast<int>(index.extent(1))) << "query " << i;
      std::vector<int> found;
      for (int k = 0; k < count(i); ++k)
        found.push_back(index(i, k));
      ASSERT_EQ(found, expected) << "query " << i;
      pairs += static_cast<long>(found.size());
      longest = std::max(longest, count(i));
    }
    EXPECT_GT(pairs, 0);
    EXPECT_GE(static_cast<int>(list.index.extent(1)), longest);
    // a second build over the same points reuses the storage and gives the same list
    const NeighborList again =
        storage.template build<Pairs::other_set>(grid.grid(), x, xq, id, queries);
    EXPECT_EQ(again.index.data(), list.index.data());
    capacity = static_cast<int>(list.index.extent(1));
  };
  int capacity = 0, wider = 0;
  expect_list(cutoff, capacity);
  expect_list(2.0 * cutoff, wider);
  EXPECT_GT(wider, capacity);
}

TEST(NeighborSearch, BetweenTwoSets2D) {
  expect_brute_force_between<2>(5, 0.061);
}
TEST(NeighborSearch, BetweenTwoSets3D) {
  expect_brute_force_between<3>(9, 0.17);
}

// With a Verlet skin the list holds every pair within r_c + skin at the binned positions; after
// every particle has moved by just under skin / 2 (no rebuild), the loops get exactly the pairs
// within r_c at the new positions, as brute force finds them.
template <int Dim>
void expect_skin_keeps_every_pair(unsigned seed, double cutoff, double skin) {
  const int n = 1500;
  const std::vector<double> start = random_layout<Dim>(n, 0.1, 0.9, seed);
  Particles<Dim> p;
  p.keeps_binned = true;
  p.allocate_state(n);
  from_host(HostField{"x", Dim, false, start, {}}, p.x);
  Kokkos::deep_copy(p.x_binned, p.x);
  const auto id = p.id;
  Kokkos::parallel_for(
      "test::ids", each_particle(n), KOKKOS_LAMBDA(const int i) { id(i) = i; });
  Vec<Dim> lo, hi;
  for (int d = 0; d < Dim; ++d) {
    lo[d] = 0.0;
    hi[d] = 1.0;
  }
  NeighborGrid<Dim> grid(lo, hi, cutoff, skin);
  grid.bin(p);

  const auto brute_force = [&](const std::vector<double>& x, double radius) {
    std::vector<std::set<int>> pairs(n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d)
          r2 += (x[i * Dim + d] - x[j * Dim + d]) * (x[i * Dim + d] - x[j * Dim + d]);
        if (j != i && r2 < radius * radius)
          pairs[i].insert(j);
      }
    return pairs;
  };
  // the list's rows, by id: the pairs within the reach at the binned positions
  const auto count =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid.neighbors().count);
  const auto index =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid.neighbors().index);
  const auto ids = to_host("id", p.id).integer;
  std::vector<std::set<int>> listed(n);
  for (int k = 0; k < n; ++k)
    for (int e = 0; e < count(k); ++e)
      listed[ids[k]].insert(ids[index(k, e)]);
  EXPECT_EQ(listed, brute_force(start, cutoff + skin));

  // every particle moves 0.49 skin in a random direction; the list is not rebuilt
  std::mt19937 gen(seed + 7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> x = to_host("x", p.x).real, moved(start.size());
  for (int k = 0; k < n; ++k) {
    Vec<Dim> dir;
    for (int d = 0; d < Dim; ++d)
      dir[d] = normal(gen);
    const double length = norm(dir);
    for (int d = 0; d < Dim; ++d) {
      const std::size_t c = static_cast<std::size_t>(k) * Dim + d;
      x[c] += 0.49 * skin * dir[d] / length;
      moved[static_cast<std::size_t>(ids[k]) * Dim + d] = x[c];
    }
  }
  from_host(HostField{"x", Dim, false, x, {}}, p.x);
  const auto found = grid_neighbors(grid, p);
  const auto expected = brute_force(moved, cutoff);
  long pairs = 0;
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(found[i], expected[i]) << "particle " << i;
    pairs += static_cast<long>(expected[i].size());
  }
  EXPECT_GT(pairs, 0);
}

TEST(NeighborSearch, SkinKeepsEveryPairWithinTheCutoff2D) {
  expect_skin_keeps_every_pair<2>(13, 0.061, 0.02);
}
TEST(NeighborSearch, SkinKeepsEveryPairWithinTheCutoff3D) {
  expect_skin_keeps_every_pair<3>(17, 0.17, 0.05);
}

// skin: the state holds the binned positions too (a Verlet skin), which are permuted with it
template <int Dim>
void expect_consistent_permutation(bool skin) {
  // a shuffled layout, so that binning has to move nearly every particle
  Particles<Dim> p = make_particles<Dim>(random_layout<Dim>(4000, 0.0, 1.0, 3));
  if (skin) {
    p.keeps_binned = true;
    p.x_binned = allocate<VectorField<Dim>>("x_binned", p.n);
    Kokkos::deep_copy(p.x_binned, p.x);
  }
  const HostFields before = [&] {
    HostFields f;
    p.for_each_state_field([&](const char* name, auto& view) { f.push_back(to_host(name, view)); });
    return f;
  }();
  Vec<Dim> lo, hi;
  for (int d = 0; d < Dim; ++d) {
    lo[d] = 0.0;
    hi[d] = 1.0;
  }
  NeighborGrid<Dim> grid(lo, hi, 0.05);
  grid.bin(p);
  const auto id = to_host("id", p.id).integer;
  int fields = 0;
  p.for_each_state_field([&](const char* name, auto& view) {
    const HostField after = to_host(name, view);
    const HostField& old = *find_field(before, name);
    ++fields;
    for (int k = 0; k < p.n; ++k)
      for (int c = 0; c < after.components; ++c) {
        const std::size_t now = static_cast<std::size_t>(k) * after.components + c;
        const std::size_t then = static_cast<std::size_t>(id[k]) * after.components + c;
        if (after.integral)
          ASSERT_EQ(after.integer[now], old.integer[then]) << name << " at " << k;
        else
          ASSERT_EQ(after.real[now], old.real[then]) << name << " at " << k;
      }
  });
  EXPECT_EQ(fields, skin ? 7 : 6);

  // sorted by cell, and by previous index within a cell (a stable sort), the cells' offsets
  // those of their particles
  const auto expect_sorted = [&](const char* binning) {
    const auto x = to_host("x", p.x).real;
    const auto now = to_host("id", p.id).integer;
    const auto start =
        Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), grid.grid().cell_start);
    ASSERT_EQ(start(grid.grid().total), p.n) << binning;
    int previous_key = -1, previous_id = -1;
    for (int k = 0; k < p.n; ++k) {
      Vec<Dim> xk;
      for (int d = 0; d < Dim; ++d)
        xk[d] = x[static_cast<std::size_t>(k) * Dim + d];
      const int key = grid.grid().key(xk);
      ASSERT_GE(key, previous_key) << binning;
      if (key == previous_key) {
        ASSERT_GT(now[k], previous_id) << binning;
      }
      ASSERT_GE(k, start(key)) << binning;
      ASSERT_LT(k, start(key + 1)) << binning;
      previous_key = key;
      previous_id = now[k];
    }
  };
  expect_sorted("the first binning");
  // binning an already sorted state changes nothing, and the sort's counts are zero again
  // between binnings (binning::sort_by_cell fills none)
  grid.bin(p);
  EXPECT_EQ(to_host("id", p.id).integer, id);
  expect_sorted("the second binning");
}

TEST(Binning, PermutesEveryStateField2D) {
  expect_consistent_permutation<2>(false);
}
TEST(Binning, PermutesEveryStateField3D) {
  expect_consistent_permutation<3>(false);
}
TEST(Binning, PermutesEveryStateFieldWithTheBinnedPositions2D) {
  expect_consistent_permutation<2>(true);
}
TEST(Binning, PermutesEveryStateFieldWithTheBinnedPositions3D) {
  expect_consistent_permutation<3>(true);
}

} // namespace
