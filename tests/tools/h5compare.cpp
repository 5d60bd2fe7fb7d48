// h5compare A B: exit 0 when both HDF5 files hold the same datasets with bitwise equal values
// (the determinism and restart tests), else print the first difference and exit 1.
#include "io/hdf5_file.hpp"

#include <cstdio>
#include <cstring>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: h5compare A.h5 B.h5\n");
    return 2;
  }
  try {
    const auto a = tensio::Hdf5File::open(argv[1]);
    const auto b = tensio::Hdf5File::open(argv[2]);
    if (a.datasets() != b.datasets()) {
      std::fprintf(stderr, "%s and %s hold different datasets\n", argv[1], argv[2]);
      return 1;
    }
    for (const auto& name : a.datasets()) {
      const auto fa = a.read(name), fb = b.read(name);
      const bool same = fa.integral == fb.integral && fa.components == fb.components &&
                        (fa.integral ? fa.integer == fb.integer
                                     : fa.real.size() == fb.real.size() &&
                                           std::memcmp(fa.real.data(), fb.real.data(),
                                                       fa.real.size() * sizeof(double)) == 0);
      if (!same) {
        std::fprintf(stderr, "%s: dataset %s differs from %s\n", argv[1], name.c_str(), argv[2]);
        return 1;
      }
    }
    std::printf("%s and %s: %zu datasets, bitwise equal\n", argv[1], argv[2], a.datasets().size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "h5compare: %s\n", e.what());
    return 2;
  }
}
