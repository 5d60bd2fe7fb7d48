// The test program's main: Kokkos is initialised once for every test of the process, but not to
// list the tests (CTest's discovery runs --gtest_list_tests, and reads every line printed as a
// test: Kokkos 3.4's warning that OMP_PROC_BIND is unset would become three tests).
#include <Kokkos_Core.hpp>
#include <gtest/gtest.h>

#include <optional>
#include <string>

int main(int argc, char** argv) {
  bool listing = false;
  for (int k = 1; k < argc; ++k)
    listing = listing || std::string(argv[k]) == "--gtest_list_tests";
  std::optional<Kokkos::ScopeGuard> kokkos;
  if (!listing)
    kokkos.emplace(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
