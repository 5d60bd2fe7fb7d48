// The heaviest loops' row sums (sum_over_pairs and sum_of_kernel_values,
// kernels/neighbor_list.hpp), the pairs' kernel they read (kernels/pair_kernel.hpp) and their
// reads (kernels/gather.hpp): on a list whose rows also hold entries beyond r_c (as a Verlet
// skin's do), the pairs' kernel is W_ij and dW/dr / r within r_c and zero beyond; sum_over_pairs
// gives for_each_neighbor's sums with each pair's F_ij, and sum_of_kernel_values the sum of W_ij
// over the pairs within r_c, to rounding where the build sums in SIMD lanes (TENSIO_NATIVE) and
// bitwise where it sums in the row's order; a gather reads a field in a CPU's row-major layout and
// in a GPU's column-major one, and a neighbour list's rows in both.
#include "kernels/pair_kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace tensio;

template <class Shape>
void expect_row_sums_of(const smoothing::Kernel<Shape, 2>& kernel) {
  constexpr int n = 60;
  VectorField<2> x("x", n);
  NeighborList list;
  list.count = IndexField("count", n);
  list.index = NeighborIndex("index", n, n - 1);
  list.cutoff_squared = 1.0;
  // a jittered line, spacing 0.1: a row holds every other particle, most beyond r_c = 1
  Kokkos::parallel_for(
      each_particle(n), KOKKOS_LAMBDA(const int i) {
        x(i, 0) = 0.1 * i + 0.01 * compat::sin(7.0 * i);
        x(i, 1) = 0.02 * compat::cos(3.0 * i);
        list.count(i) = n - 1;
        for (int k = 0; k < n - 1; ++k)
          list.index(i, k) = k < i ? k : k + 1;
      });
  PairKernel pairs;
  pair_kernel::values(list, kernel, x, true, pairs, n);
  ASSERT_EQ(pairs.w.extent(0), list.index.extent(0));
  ASSERT_EQ(pairs.f.extent(1), list.index.extent(1));
  PairKernel none;
  EXPECT_THROW(require_pairs(list, none.f, "a loop"), std::logic_error);
  Kokkos::View<double*[3], MemSpace> expected("expected", n), summed("summed", n);
  Kokkos::View<int*> within("within", n), mismatched("mismatched", n);
  Kokkos::parallel_for(
      each_particle(n), KOKKOS_LAMBDA(const int i) {
        const Vec<2> xi = load<2>(x, i);
        double r_sum = 0.0, weighted = 0.0, w_sum = 0.0;
        int count = 0, wrong = 0, k = 0;
        for_each_listed(list, x, i, xi, [&](const int j, const Vec<2>& rij, const double r2) {
          const bool inside = r2 < 1.0;
          const double r = compat::sqrt(r2);
          // the pairs' kernel: the kernel's own values within r_c, zero beyond
          if (pairs.f(i, k) != (inside ? kernel.derivative_over_r(r) : 0.0) ||
              pairs.w(i, k) != (inside ? kernel.value(r) : 0.0))
            ++wrong;
          if (inside) {
            r_sum += r;
            weighted += j * rij[0] * kernel.derivative_over_r(r);
            w_sum += j * kernel.value(r);
            ++count;
          }
          ++k;
        });
        expected(i, 0) = r_sum;
        expected(i, 1) = weighted;
        expected(i, 2) = w_sum;
        within(i) = count;
        mismatched(i) = wrong;
        const Vec<2> s = sum_over_pairs<2>(
            list, pairs, gather(x), i, xi,
            [&](const int j, const Vec<2>& rij, const double r2, const double f_ij, Vec<2>& t) {
              t[0] = r2 < 1.0 ? compat::sqrt(r2) : 0.0;
              t[1] = j * rij[0] * f_ij;
            });
        summed(i, 0) = s[0];
        summed(i, 1) = s[1];
        summed(i, 2) = sum_of_kernel_values(
            list, pairs, i, [&](const int j, const double w_ij) { return j * w_ij; });
      });
  const auto e = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), expected);
  const auto s = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), summed);
  const auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), within);
  const auto wrong = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mismatched);
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(wrong(i), 0) << i;
    EXPECT_GE(w(i), 9) << i;
    EXPECT_LT(w(i), 25) << i; // so that the rows hold entries beyond r_c
    for (int c = 0; c < 3; ++c) {
#if defined(TENSIO_SIMD_LOOPS)
      EXPECT_NEAR(s(i, c), e(i, c), 1e-13 * (std::abs(e(i, c)) + 1.0)) << i << " " << c;
#else
      EXPECT_EQ(s(i, c), e(i, c)) << i << " " << c;
#endif
    }
  }
}

// Each kernel's support beyond r_c = 1 (support 2 h or 3 h = 1.5): the pairs' kernel is zero
// beyond r_c by its select, not by the kernel's support; and its values are the scalar
// expressions' bits, whatever lanes the stage computes them in (kernel_of_distances, cloned for
// AVX2 where the build clones it).
TEST(RowSum, SumsThePairsWithinTheCutoffWithTheirKernelAsForEachNeighbor) {
  expect_row_sums_of(smoothing::Kernel<smoothing::Spiky3, 2>(0.5));
  expect_row_sums_of(smoothing::Kernel<smoothing::QuinticSpline, 2>(0.5));
  expect_row_sums_of(smoothing::Kernel<smoothing::CubicSpline, 2>(0.75));
  expect_row_sums_of(smoothing::Kernel<smoothing::WendlandC2, 2>(0.75));
}

TEST(Gather, ReadsRowAndColumnMajorFieldsAndRows) {
  Kokkos::View<double* [3], Kokkos::LayoutRight, Kokkos::HostSpace> right("right", 5);
  Kokkos::View<double* [3], Kokkos::LayoutLeft, Kokkos::HostSpace> left("left", 5);
  Kokkos::View<int**, Kokkos::LayoutRight, Kokkos::HostSpace> rows("rows", 4, 6);
  Kokkos::View<int**, Kokkos::LayoutLeft, Kokkos::HostSpace> columns("columns", 4, 6);
  for (int j = 0; j < 5; ++j)
    for (int d = 0; d < 3; ++d)
      right(j, d) = left(j, d) = 10.0 * j + d;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 6; ++k)
      rows(i, k) = columns(i, k) = 100 * i + k;
  const auto r = gather(right);
  const auto l = gather(left);
  for (int j = 0; j < 5; ++j)
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(r(j, d), 10.0 * j + d);
      EXPECT_EQ(l(j, d), 10.0 * j + d);
    }
  for (int i = 0; i < 4; ++i) {
    const auto row = gather_row(rows, i);
    const auto column = gather_row(columns, i);
    for (int k = 0; k < 6; ++k) {
      EXPECT_EQ(row(k), 100 * i + k);
      EXPECT_EQ(column(k), 100 * i + k);
    }
  }
  Kokkos::View<double*, Kokkos::HostSpace> scalar("scalar", 3);
  scalar(2) = 4.5;
  EXPECT_EQ(gather(scalar)(2), 4.5);
  // a list of capacity 0 has rows to gather, with no entries to read
  Kokkos::View<int**, Kokkos::LayoutRight, Kokkos::HostSpace> empty("empty", 4, 0);
  EXPECT_EQ(gather_row(empty, 3).data, empty.data());
}

} // namespace
