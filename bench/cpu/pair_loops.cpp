// The pair loops alone, on a 2D lattice of side x side particles (316 unless given) jittered by a
// fraction of dx, with a Verlet skin's list (rows to r_c + skin, r_c = 3 dx, spiky3): the
// pair_kernel stage (W_ij and F_ij, and F_ij alone) and the momentum loop (pressure and laplacian
// viscosity), each the best of five rounds of 50 launches. Prints the milliseconds per launch and
// the cycles per pair within r_c, times the threads (the clock read from /proc/cpuinfo). Built and
// run by hand against the Kokkos that the build uses, with the build's flags
// (cmake/TensioHostVector.cmake); -I another checkout of the project measures its loops instead:
//   K=~/.cache/tensio/kokkos-3.4.01-openmp/kokkos
//   g++ -O3 -fopenmp -std=c++17 -fno-math-errno -fno-trapping-math -DTENSIO_HOST_CLONES=1 -I. \
//     -Ibuild/openmp/generated \
//     -isystem $K/include bench/cpu/pair_loops.cpp $K/lib/libkokkoscore.a -ldl -o /tmp/pair_loops
//   OMP_NUM_THREADS=2 OMP_PROC_BIND=spread /tmp/pair_loops [skin_over_dx] [jitter] [side]
// (0.15, 0.3 and 316 unless given)
// (bench/results/cpu/pair_kernel_simd.md)
#include "kernels/momentum.hpp"
#include "kernels/pair_kernel.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

using namespace tensio;

namespace {

double clock_hz() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("cpu MHz", 0) == 0)
      return std::stod(line.substr(line.find(':') + 1)) * 1e6;
  return 0.0;
}

} // namespace

int main(int argc, char** argv) {
  // the positional arguments; Kokkos's own (--kokkos-...) are left to Kokkos::initialize
  std::vector<const char*> given;
  for (int k = 1; k < argc; ++k)
    if (std::string(argv[k]).rfind("--", 0) != 0)
      given.push_back(argv[k]);
  const double skin = given.size() > 0 ? std::atof(given[0]) : 0.15;
  const double jitter = given.size() > 1 ? std::atof(given[1]) : 0.3;
  const int side = given.size() > 2 ? std::atoi(given[2]) : 316;
  if (side < 10 || side > 2000) {
    std::fprintf(stderr, "pair_loops: the lattice's side is 10 to 2000 particles, not %s\n",
                 given[2]);
    return 2;
  }
  Kokkos::initialize(argc, argv);
  {
    const int n = side * side;
    constexpr int capacity = 64, reach_cells = 4;
    const double dx = 1.0e-3, h = dx, cutoff = 3.0 * h, reach = cutoff + skin * dx;
    VectorField<2> x("x", n), v("v", n), a("a", n);
    ScalarField m("m", n), rho("rho", n), volume("volume", n), p("p", n);
    NeighborList list;
    list.count = IndexField("count", n);
    list.index = NeighborIndex("index", n, capacity);
    list.cutoff_squared = skin > 0.0 ? cutoff * cutoff : 1e300;
    const auto xh = Kokkos::create_mirror_view(x);
    const auto vh = Kokkos::create_mirror_view(v);
    const auto mh = Kokkos::create_mirror_view(m), rh = Kokkos::create_mirror_view(rho);
    const auto volh = Kokkos::create_mirror_view(volume), ph = Kokkos::create_mirror_view(p);
    unsigned seed = 1;
    const auto random = [&]() { // in [-0.5, 0.5)
      seed = seed * 1664525u + 1013904223u;
      return (seed >> 8) / double(1 << 24) - 0.5;
    };
    for (int i = 0; i < n; ++i) {
      xh(i, 0) = (i % side + jitter * random()) * dx;
      xh(i, 1) = (i / side + jitter * random()) * dx;
      vh(i, 0) = random();
      vh(i, 1) = random();
      rh(i) = 1000.0 + random();
      mh(i) = 1000.0 * dx * dx;
      volh(i) = mh(i) / rh(i);
      ph(i) = 100.0 * random();
    }
    const auto count = Kokkos::create_mirror_view(list.count);
    const auto index = Kokkos::create_mirror_view(list.index);
    long listed = 0, within = 0;
    for (int i = 0; i < n; ++i) {
      const int ix = i % side, iy = i / side;
      int k = 0;
      for (int oy = -reach_cells; oy <= reach_cells; ++oy)
        for (int ox = -reach_cells; ox <= reach_cells; ++ox) {
          const int jx = ix + ox, jy = iy + oy, j = jy * side + jx;
          if (jx < 0 || jy < 0 || jx >= side || jy >= side || j == i)
            continue;
          const double rx = xh(i, 0) - xh(j, 0), ry = xh(i, 1) - xh(j, 1);
          const double r2 = rx * rx + ry * ry;
          if (r2 < reach * reach && k < capacity) {
            index(i, k++) = j;
            within += r2 < cutoff * cutoff;
          }
        }
      std::sort(&index(i, 0), &index(i, 0) + k);
      count(i) = k;
      listed += k;
    }
    Kokkos::deep_copy(x, xh);
    Kokkos::deep_copy(v, vh);
    Kokkos::deep_copy(m, mh);
    Kokkos::deep_copy(rho, rh);
    Kokkos::deep_copy(volume, volh);
    Kokkos::deep_copy(p, ph);
    Kokkos::deep_copy(list.count, count);
    Kokkos::deep_copy(list.index, index);
    const smoothing::Kernel<smoothing::Spiky3, 2> kernel(h);
    PairKernel pairs;
    momentum::Terms<2> terms;
    terms.eta = 1e-3;
    const int threads = Kokkos::DefaultExecutionSpace().concurrency();
    const double hz = clock_hz();
    std::printf("%d particles, %.2f listed and %.2f within r_c each (skin %.2f dx, jitter %.2f "
                "dx), %d threads, %.3f GHz\n",
                n, double(listed) / n, double(within) / n, skin, jitter, threads, hz * 1e-9);
    const auto time = [&](const char* name, auto&& launch) {
      launch();
      Kokkos::fence();
      double best = 1e30;
      for (int round = 0; round < 5; ++round) {
        const auto start = std::chrono::steady_clock::now();
        for (int q = 0; q < 50; ++q)
          launch();
        Kokkos::fence();
        const std::chrono::duration<double> t = std::chrono::steady_clock::now() - start;
        best = std::min(best, t.count() / 50);
      }
      std::printf("%-24s %8.3f ms %6.2f cycles per pair within r_c\n", name, best * 1e3,
                  best * threads * hz / within);
    };
    time("pair_kernel (W and F)", [&] { pair_kernel::values(list, kernel, x, true, pairs, n); });
    time("pair_kernel (F)", [&] { pair_kernel::values(list, kernel, x, false, pairs, n); });
    pair_kernel::values(list, kernel, x, true, pairs, n);
    time("momentum",
         [&] { momentum::acceleration(list, pairs, terms, x, v, m, rho, volume, p, a, n); });
  }
  Kokkos::finalize();
}
