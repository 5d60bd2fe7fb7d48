// The decomposition into slabs of cell columns (src/parallel/slabs.hpp): balanced by particle
// count, every column owned by one rank, ranks without particles where columns run short, and
// moved only when the load has drifted past the threshold.
#include "parallel/slabs.hpp"

#include <gtest/gtest.h>

#include <numeric>

namespace {

using tensio::parallel::balance_slabs;

long owned_by(const tensio::parallel::Slabs& s, const std::vector<long>& per_column, int r) {
  return std::accumulate(per_column.begin() + s.begin(r), per_column.begin() + s.end(r), 0L);
}

TEST(Slabs, SplitEvenColumnsEvenly) {
  const std::vector<long> per_column(12, 10);
  const auto s = balance_slabs(per_column, 4);
  ASSERT_EQ(s.ranks(), 4);
  for (int r = 0; r < 4; ++r)
    EXPECT_EQ(owned_by(s, per_column, r), 30) << "rank " << r;
  for (int c = 0; c < 12; ++c)
    EXPECT_EQ(s.owner(c), c / 3) << "column " << c;
}

TEST(Slabs, BalanceByParticlesNotColumns) {
  // a drop: few particles at the edges, many in the middle
  const std::vector<long> per_column{1, 5, 20, 30, 30, 20, 5, 1};
  const auto s = balance_slabs(per_column, 2);
  EXPECT_EQ(owned_by(s, per_column, 0), 56);
  EXPECT_EQ(owned_by(s, per_column, 1), 56);
  EXPECT_EQ(s.end(0), 4);
}

TEST(Slabs, EveryColumnHasOneOwner) {
  const std::vector<long> per_column{0, 0, 7, 3, 0, 9, 1, 0, 0, 4};
  for (int ranks = 1; ranks <= 12; ++ranks) {
    const auto s = balance_slabs(per_column, ranks);
    EXPECT_EQ(s.begin(0), 0);
    EXPECT_EQ(s.end(ranks - 1), 10);
    long total = 0;
    for (int r = 0; r < ranks; ++r) {
      EXPECT_LE(s.begin(r), s.end(r));
      total += owned_by(s, per_column, r);
      for (int c = s.begin(r); c < s.end(r); ++c)
        EXPECT_EQ(s.owner(c), r) << ranks << " ranks, column " << c;
    }
    EXPECT_EQ(total, 24);
  }
}

TEST(Slabs, MoreRanksThanColumnsLeavesRanksEmpty) {
  const std::vector<long> per_column{4, 4, 4};
  const auto s = balance_slabs(per_column, 5);
  int empty = 0;
  for (int r = 0; r < 5; ++r)
    empty += s.empty(r) ? 1 : 0;
  EXPECT_EQ(empty, 2);
  for (int c = 0; c < 3; ++c)
    EXPECT_FALSE(s.empty(s.owner(c)));
}

TEST(Slabs, NoParticlesGoToTheFirstRank) {
  const auto s = balance_slabs(std::vector<long>(6, 0), 3);
  EXPECT_EQ(s.owner(0), 0);
  EXPECT_EQ(s.owner(5), 0);
}

TEST(Slabs, ImbalanceIsTheMostOverTheMean) {
  const std::vector<long> per_column{10, 10, 10, 30};
  tensio::parallel::Slabs s;
  s.first = {0, 2, 4};
  EXPECT_DOUBLE_EQ(tensio::parallel::imbalance(s, per_column), 40.0 * 2 / 60 - 1.0);
  EXPECT_EQ(tensio::parallel::imbalance(s, std::vector<long>(4, 0)), 0.0);
}

TEST(Slabs, MoveOnlyPastTheThreshold) {
  using tensio::parallel::rebalance;
  bool moved = false;
  // no slabs yet: balanced
  const auto start = rebalance({}, std::vector<long>(20, 10), 2, moved);
  EXPECT_TRUE(moved);
  EXPECT_EQ(start.end(0), 10);
  // 4 % more on rank 0 than the mean: kept
  std::vector<long> drifted(20, 10);
  drifted[0] = 18;
  auto kept = rebalance(start, drifted, 2, moved);
  EXPECT_FALSE(moved);
  EXPECT_EQ(kept.first, start.first);
  // 9 % more than the mean, where balanced slabs are even: moved
  drifted[0] = 30;
  kept = rebalance(start, drifted, 2, moved);
  EXPECT_TRUE(moved);
  EXPECT_EQ(kept.end(0), 9);
  // more ranks, or other columns: balanced anew
  rebalance(start, drifted, 3, moved);
  EXPECT_TRUE(moved);
  rebalance(start, std::vector<long>(24, 10), 2, moved);
  EXPECT_TRUE(moved);
  // slabs that cannot be balanced better are kept however unbalanced: 12 ranks for 3 columns
  const std::vector<long> few{5, 50, 5};
  const auto best = rebalance({}, few, 12, moved);
  rebalance(best, few, 12, moved);
  EXPECT_FALSE(moved);
}

} // namespace
