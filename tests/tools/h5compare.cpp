// h5compare A B [--ignore PREFIX]...: exit 0 when both HDF5 files hold the same datasets with
// bitwise equal values (the determinism and restart tests), else print the first difference and
// exit 1. Datasets whose names start with an ignored prefix are left out of the comparison.
#include "io/hdf5_file.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

namespace {

std::vector<std::string> compared(const tensio::Hdf5File& file,
                                  const std::vector<std::string>& ignored) {
  std::vector<std::string> names;
  for (const auto& name : file.datasets()) {
    bool skip = false;
    for (const auto& prefix : ignored)
      skip = skip || name.rfind(prefix, 0) == 0;
    if (!skip)
      names.push_back(name);
  }
  return names;
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> ignored;
  for (int a = 3; a + 1 < argc; a += 2)
    if (std::string(argv[a]) == "--ignore")
      ignored.emplace_back(argv[a + 1]);
  if (argc < 3 || argc % 2 == 0 || ignored.size() != static_cast<std::size_t>(argc - 3) / 2) {
    std::fprintf(stderr, "usage: h5compare A.h5 B.h5 [--ignore PREFIX]...\n");
    return 2;
  }
  try {
    const auto a = tensio::Hdf5File::open(argv[1]);
    const auto b = tensio::Hdf5File::open(argv[2]);
    const auto names = compared(a, ignored);
    if (names != compared(b, ignored)) {
      std::fprintf(stderr, "%s and %s hold different datasets\n", argv[1], argv[2]);
      return 1;
    }
    for (const auto& name : names) {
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
    std::printf("%s and %s: %zu datasets, bitwise equal\n", argv[1], argv[2], names.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "h5compare: %s\n", e.what());
    return 2;
  }
}
