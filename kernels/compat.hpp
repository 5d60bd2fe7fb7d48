#pragma once
// The one place that knows what moved between Kokkos 3.4 and Kokkos 4.x.
// - Mathematical functions live in Kokkos::Experimental in 3.4 and in Kokkos from 4.0.
// - ScopedRegion arrived in 4.1: ProfilingRegion is our RAII type over push/popRegion.
// - The thread-count argument is `--kokkos-threads` in 3.4 and `--kokkos-num-threads` in 4.x.
// - Kokkos has no query of the device's memory: device_memory_bytes() asks CUDA or HIP, and
//   gpu_interface() names which of the two a build's memory belongs to.
// No code outside this header names a backend type (Cuda, HIP, OpenMP): code uses the default
// execution space, and info_backend() gives its name.
#include <Kokkos_Core.hpp>

#include <fstream>
#include <sstream>
#include <string>

namespace tensio::compat {

#if KOKKOS_VERSION >= 40000
using Kokkos::acos;
using Kokkos::atan2;
using Kokkos::cos;
using Kokkos::exp;
using Kokkos::fabs;
using Kokkos::floor;
using Kokkos::isfinite;
using Kokkos::pow;
using Kokkos::sin;
using Kokkos::sqrt;
#else
using Kokkos::Experimental::acos;
using Kokkos::Experimental::atan2;
using Kokkos::Experimental::cos;
using Kokkos::Experimental::exp;
using Kokkos::Experimental::fabs;
using Kokkos::Experimental::floor;
using Kokkos::Experimental::isfinite;
using Kokkos::Experimental::pow;
using Kokkos::Experimental::sin;
using Kokkos::Experimental::sqrt;
#endif

inline std::string threads_argument(int threads) {
#if KOKKOS_VERSION >= 40000
  return "--kokkos-num-threads=" + std::to_string(threads);
#else
  return "--kokkos-threads=" + std::to_string(threads);
#endif
}

// What the default execution space runs on, in words: the GPU's name for CUDA and HIP (from
// Kokkos's own configuration report), else the host processor's model.
inline std::string device_description() {
  std::ostringstream config;
  Kokkos::print_configuration(config, true);
  std::istringstream lines(config.str());
  for (std::string line; std::getline(lines, line);) {
    const auto at = line.find("[ 0 ] : ");
    if (at != std::string::npos && line.find("Kokkos::") != std::string::npos)
      return line.substr(at + 8);
  }
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0)
      return line.substr(line.find(':') + 2);
  return "unknown";
}

// The total memory of the GPU that the default execution space allocates in, in bytes; 0 for
// the host backends (whose fields live in the host's memory) or where no GPU answers.
inline double device_memory_bytes() {
  std::size_t free_bytes = 0, total_bytes = 0;
#if defined(KOKKOS_ENABLE_CUDA)
  const bool answered = cudaMemGetInfo(&free_bytes, &total_bytes) == cudaSuccess;
#elif defined(KOKKOS_ENABLE_HIP)
  const bool answered = hipMemGetInfo(&free_bytes, &total_bytes) == hipSuccess;
#else
  const bool answered = false;
  (void)free_bytes;
#endif
  return answered ? static_cast<double>(total_bytes) : 0.0;
}

// The GPU programming interface whose memory the default execution space allocates in: "cuda",
// "hip", or "" for the host backends.
inline std::string gpu_interface() {
#if defined(KOKKOS_ENABLE_CUDA)
  return "cuda";
#elif defined(KOKKOS_ENABLE_HIP)
  return "hip";
#else
  return "";
#endif
}

inline int concurrency() {
#if KOKKOS_VERSION >= 40000
  return Kokkos::DefaultExecutionSpace().concurrency();
#else
  return Kokkos::DefaultExecutionSpace::concurrency();
#endif
}

// A reduction functor's join takes volatile references in Kokkos 3 and plain ones in Kokkos 4
// (which deprecates the volatile form): join(TENSIO_JOIN_VOLATILE T& dst,
// const TENSIO_JOIN_VOLATILE T& src).
#if KOKKOS_VERSION >= 40000
#define TENSIO_JOIN_VOLATILE
#else
#define TENSIO_JOIN_VOLATILE volatile
#endif

// Before a loop over a neighbour row: its pairs are summed in SIMD lanes into the variables
// listed (scalars: GCC 12 does not vectorise an array section's reduction), where the build
// vectorises the host's neighbour loops (TENSIO_NATIVE, cmake/TensioHostVector.cmake). Elsewhere,
// GPUs included, the loop sums in row order. Either way each particle's sum has one order, whatever
// the thread count.
#define TENSIO_PRAGMA(text) _Pragma(#text)
#if defined(TENSIO_SIMD_LOOPS)
#define TENSIO_SIMD_SUM(...) TENSIO_PRAGMA(omp simd reduction(+ : __VA_ARGS__))
#else
#define TENSIO_SIMD_SUM(...)
#endif

// A host function of a neighbour loop compiled twice, for the x86-64 baseline and for AVX2, the
// processor picking one when the program loads (GCC's target_clones, on glibc's ifuncs): AVX2
// without FMA, so every operation rounds as in the baseline, and the results are the same bits on
// any x86-64. The build defines TENSIO_HOST_CLONES for the Serial and OpenMP backends on x86-64
// where the compiler clones a function template (cmake/TensioHostVector.cmake); elsewhere (GPUs,
// TENSIO_NATIVE, Clang, other processors) the function is an inline function of host and device.
#if defined(TENSIO_HOST_CLONES) && !defined(KOKKOS_ENABLE_CUDA) && !defined(KOKKOS_ENABLE_HIP)
#define TENSIO_CLONED_FUNCTION __attribute__((target_clones("avx2", "default")))
#else
#define TENSIO_CLONED_FUNCTION KOKKOS_INLINE_FUNCTION
#endif

// Opens a named Kokkos Tools region for the lifetime of the object.
class ProfilingRegion {
public:
  explicit ProfilingRegion(const std::string& name) { Kokkos::Profiling::pushRegion(name); }
  ~ProfilingRegion() { Kokkos::Profiling::popRegion(); }
  ProfilingRegion(const ProfilingRegion&) = delete;
  ProfilingRegion& operator=(const ProfilingRegion&) = delete;
};

} // namespace tensio::compat
