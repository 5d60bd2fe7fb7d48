// The diagnostics' totals (kernels/diagnostics.hpp) are reproducible: the same bits for the
// particles in any order and split over "ranks" in any way, and within a few ulps of the sums
// taken in long double, where a plain sum in another order differs in its last bits.
#include "kernels/diagnostics.hpp"
#include "momentum_fixture.hpp"
#include "ranks_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace {

using namespace tensio;

constexpr int n = 4000;

struct Drop {
  std::vector<double> x, v, m;
};

// A drop of uneven masses moving about its centre near the origin, so that the moments cancel.
Drop random_drop(std::mt19937& gen) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0), mass(0.5e-6, 1.5e-6);
  Drop d;
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 2; ++a) {
      d.x.push_back(1.7e-3 * unit(gen));
      d.v.push_back(0.1 * unit(gen));
    }
    d.m.push_back(mass(gen));
  }
  return d;
}

diagnostics::Totals<2> totals_of(const Drop& d, int begin, int end, long count,
                                 const reproducible::SumRanks& ranks = {}) {
  const std::vector<double> x(d.x.begin() + 2 * begin, d.x.begin() + 2 * end),
      v(d.v.begin() + 2 * begin, d.v.begin() + 2 * end), m(d.m.begin() + begin, d.m.begin() + end);
  const Particles<2> p = test::particles_from<2>(x, v, std::vector<double>(m.size(), 1000.0), m);
  return diagnostics::totals<2>(p.x, p.v, p.m, end - begin, count, ranks);
}

Drop permuted(const Drop& d, const std::vector<int>& order) {
  Drop out;
  for (int i : order) {
    out.x.insert(out.x.end(), {d.x[2 * i], d.x[2 * i + 1]});
    out.v.insert(out.v.end(), {d.v[2 * i], d.v[2 * i + 1]});
    out.m.push_back(d.m[i]);
  }
  return out;
}

TEST(Diagnostics, TotalsAreTheSameInAnyOrderAndSplit) {
  std::mt19937 gen(3);
  const Drop drop = random_drop(gen);
  const auto whole = totals_of(drop, 0, n, n);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), gen);
  const auto shuffled = totals_of(permuted(drop, order), 0, n, n);
  EXPECT_EQ(shuffled.mass, whole.mass);
  EXPECT_EQ(shuffled.kinetic_energy, whole.kinetic_energy);
  for (int d = 0; d < 2; ++d) {
    EXPECT_EQ(shuffled.center_of_mass[d], whole.center_of_mass[d]);
    EXPECT_EQ(shuffled.lower[d], whole.lower[d]);
    EXPECT_EQ(shuffled.upper[d], whole.upper[d]);
  }
  EXPECT_EQ(shuffled.max_speed, whole.max_speed);

  // three "ranks" with a part each, their collectives played in rounds (ranks_fixture.hpp)
  const std::vector<int> cuts{0, 1000, 2777, n};
  test::PlayedRanks played;
  for (int round = 0; round < test::PlayedRanks::rounds; ++round) {
    for (int r = 0; r < 3; ++r) {
      const auto split = totals_of(drop, cuts[r], cuts[r + 1], n, played.collectives());
      if (round == test::PlayedRanks::rounds - 1) {
        EXPECT_EQ(split.mass, whole.mass) << "rank " << r;
        EXPECT_EQ(split.kinetic_energy, whole.kinetic_energy) << "rank " << r;
        EXPECT_EQ(split.center_of_mass[0], whole.center_of_mass[0]) << "rank " << r;
        EXPECT_EQ(split.center_of_mass[1], whole.center_of_mass[1]) << "rank " << r;
      }
    }
    played.next_round();
  }

  long double mass = 0.0L, energy = 0.0L, moment = 0.0L;
  double plain = 0.0, reversed = 0.0;
  for (int i = 0; i < n; ++i) {
    mass += drop.m[i];
    energy +=
        0.5L * drop.m[i] * (drop.v[2 * i] * drop.v[2 * i] + drop.v[2 * i + 1] * drop.v[2 * i + 1]);
    moment += static_cast<long double>(drop.m[i]) * drop.x[2 * i];
    plain += drop.m[i] * drop.x[2 * i];
    reversed += drop.m[n - 1 - i] * drop.x[2 * (n - 1 - i)];
  }
  EXPECT_NE(plain, reversed); // what an ordered sum does
  const auto ulps = [](double value, long double exact) {
    return std::abs(value - static_cast<double>(exact)) /
           std::abs(std::nextafter(value, 0.0) - value);
  };
  EXPECT_LE(ulps(whole.mass, mass), 2.0);
  EXPECT_LE(ulps(whole.kinetic_energy, energy), 2.0);
  // the moment cancels: its error is relative to the largest term, m x of 1.5e-9 kg m
  EXPECT_LE(std::abs(whole.center_of_mass[0] * whole.mass - static_cast<double>(moment)),
            1e-15 * 1.5e-6 * 1.7e-3);
}

} // namespace
