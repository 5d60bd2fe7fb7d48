#include "app/launch_counter.hpp"

#include <Kokkos_Core.hpp>

#include <atomic>
#include <cstdint>
#include <stdexcept>

namespace tensio {
namespace {

namespace tools = Kokkos::Tools::Experimental;

std::atomic<bool> counting{false};
std::atomic<long> fors{0}, reduces{0}, scans{0}, copies{0}, fences{0};

void begin_for(const char*, std::uint32_t, std::uint64_t* id) {
  *id = 0;
  ++fors;
}
void begin_reduce(const char*, std::uint32_t, std::uint64_t* id) {
  *id = 0;
  ++reduces;
}
void begin_scan(const char*, std::uint32_t, std::uint64_t* id) {
  *id = 0;
  ++scans;
}
void end_kernel(std::uint64_t) {}
void begin_copy(Kokkos::Tools::SpaceHandle, const char*, const void*, Kokkos::Tools::SpaceHandle,
                const char*, const void*, std::uint64_t) {
  ++copies;
}
void end_copy() {}
void begin_fence(const char*, std::uint32_t, std::uint64_t* id) {
  *id = 0;
  ++fences;
}
void end_fence(std::uint64_t) {}

} // namespace

bool LaunchCounter::available() {
  return !counting && !Kokkos::Tools::profileLibraryLoaded();
}

LaunchCounter::LaunchCounter() {
  if (!available())
    throw std::logic_error("launch counter: a Kokkos tool is loaded, or another counter counts");
  counting = true;
  fors = reduces = scans = copies = fences = 0;
  tools::set_begin_parallel_for_callback(begin_for);
  tools::set_end_parallel_for_callback(end_kernel);
  tools::set_begin_parallel_reduce_callback(begin_reduce);
  tools::set_end_parallel_reduce_callback(end_kernel);
  tools::set_begin_parallel_scan_callback(begin_scan);
  tools::set_end_parallel_scan_callback(end_kernel);
  tools::set_begin_deep_copy_callback(begin_copy);
  tools::set_end_deep_copy_callback(end_copy);
  tools::set_begin_fence_callback(begin_fence);
  tools::set_end_fence_callback(end_fence);
}

LaunchCounter::~LaunchCounter() {
  tools::set_begin_parallel_for_callback(nullptr);
  tools::set_end_parallel_for_callback(nullptr);
  tools::set_begin_parallel_reduce_callback(nullptr);
  tools::set_end_parallel_reduce_callback(nullptr);
  tools::set_begin_parallel_scan_callback(nullptr);
  tools::set_end_parallel_scan_callback(nullptr);
  tools::set_begin_deep_copy_callback(nullptr);
  tools::set_end_deep_copy_callback(nullptr);
  tools::set_begin_fence_callback(nullptr);
  tools::set_end_fence_callback(nullptr);
  counting = false;
}

LaunchCounts LaunchCounter::counts() const {
  LaunchCounts c;
  c.parallel_for = fors;
  c.parallel_reduce = reduces;
  c.parallel_scan = scans;
  c.deep_copy = copies;
#if KOKKOS_VERSION >= 40000
  c.fence = fences;
#endif
  return c;
}

} // namespace tensio
