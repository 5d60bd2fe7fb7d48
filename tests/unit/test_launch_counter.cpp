// The launch counter counts each kernel launch, reduction, scan and deep copy once, and only
// while it exists.
#include "app/launch_counter.hpp"
#include "kernels/fields.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

using namespace tensio;

// Under a counter: two parallel_for, one parallel_reduce, one parallel_scan, one deep copy and
// a fence (a free function: CUDA's extended lambdas may not live in a test's body).
LaunchCounts count_known_launches() {
  const int n = 100;
  // allocated first: a View's initialisation is itself a launch
  const ScalarField a = allocate<ScalarField>("a", n);
  const ScalarField b = allocate<ScalarField>("b", n);
  LaunchCounter counter;
  EXPECT_FALSE(LaunchCounter::available());
  EXPECT_THROW(LaunchCounter(), std::logic_error);
  Kokkos::parallel_for(
      "test::fill", each_particle(n), KOKKOS_LAMBDA(const int i) { a(i) = i; });
  Kokkos::parallel_for(
      "test::double", each_particle(n), KOKKOS_LAMBDA(const int i) { a(i) *= 2.0; });
  double sum = 0.0;
  Kokkos::parallel_reduce(
      "test::sum", each_particle(n), KOKKOS_LAMBDA(const int i, double& s) { s += a(i); }, sum);
  EXPECT_EQ(sum, n * (n - 1.0));
  Kokkos::parallel_scan(
      "test::scan", each_particle(n), KOKKOS_LAMBDA(const int i, double& s, const bool final) {
        if (final)
          b(i) = s;
        s += a(i);
      });
  Kokkos::deep_copy(a, b);
  Kokkos::fence();
  return counter.counts();
}

TEST(LaunchCounter, CountsEachLaunchAndCopyOnce) {
  ASSERT_TRUE(LaunchCounter::available());
  const LaunchCounts c = count_known_launches();
  EXPECT_EQ(c.parallel_for, 2);
  EXPECT_EQ(c.parallel_reduce, 1);
  EXPECT_EQ(c.parallel_scan, 1);
  EXPECT_EQ(c.launches(), 4);
  EXPECT_EQ(c.deep_copy, 1);
#if KOKKOS_VERSION >= 40000
  EXPECT_GE(c.fence, 1);
#else
  EXPECT_EQ(c.fence, -1); // Kokkos 3.4 sends no fence events
#endif
  EXPECT_TRUE(LaunchCounter::available());
}

} // namespace
