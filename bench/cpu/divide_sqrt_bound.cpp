// The divide and square-root unit's bound on a scalar neighbour loop: nanoseconds per iteration
// of independent square roots, then with one and two divisions each (the momentum loop takes one
// square root and three divisions a pair; bench/results/cpu/issue17.md). Built and run by hand:
//   g++ -O3 -fno-tree-vectorize bench/cpu/divide_sqrt_bound.cpp -o /tmp/divide_sqrt_bound
//   /tmp/divide_sqrt_bound
// (-fno-tree-vectorize: the neighbour loops are scalar; the build targets the x86-64 baseline.)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

int main() {
  const int n = 1 << 16, rounds = 400;
  std::vector<double> a(n), b(n), c(n), out(n);
  for (int i = 0; i < n; ++i) {
    a[i] = 1.0 + i * 1e-6;
    b[i] = 2.0 + i * 1e-7;
    c[i] = 3.0 + i * 1e-8;
  }
  const char* names[] = {"sqrt", "sqrt and 1 division", "sqrt and 2 divisions"};
  double sink = 0.0;
  for (int divisions = 0; divisions < 3; ++divisions) {
    const auto start = std::chrono::steady_clock::now();
    for (int r = 0; r < rounds; ++r) {
      for (int i = 0; i < n; ++i) {
        const double s = std::sqrt(a[i] + r);
        if (divisions == 0)
          out[i] = s;
        else if (divisions == 1)
          out[i] = b[i] / s;
        else
          out[i] = b[i] / s + c[i] / (a[i] + b[i]);
      }
      sink += out[r % n];
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s: %.2f ns per iteration\n", names[divisions],
                1e9 * seconds / (static_cast<double>(n) * rounds));
  }
  std::printf("(checksum %g)\n", sink);
  return 0;
}
