// A Kokkos Tools connector that times every labelled kernel (parallel_for, _reduce and _scan):
// at exit it writes, slowest first, each label's seconds, share and launches to KERNEL_TIMER_OUT
// (default kernel_times.txt). On the OpenMP backend a kernel returns when it is done, so the
// times are the kernels' own; on a GPU they would be launch times.
//   g++ -O2 -shared -fPIC -o /tmp/libkernel_timer.so bench/cpu/kernel_timer.cpp
//   KOKKOS_PROFILE_LIBRARY=/tmp/libkernel_timer.so build/openmp/src/tensio run CASE ...
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

struct Total {
  double seconds = 0.0;
  long launches = 0;
};

std::map<std::string, Total> totals;
std::map<std::uint64_t, std::pair<std::string, Clock::time_point>> running;
std::uint64_t next_id = 0;

void begin(const char* name, std::uint64_t* id) {
  *id = next_id++;
  running[*id] = {name, Clock::now()};
}

void end(std::uint64_t id) {
  const auto it = running.find(id);
  Total& t = totals[it->second.first];
  t.seconds += std::chrono::duration<double>(Clock::now() - it->second.second).count();
  ++t.launches;
  running.erase(it);
}

} // namespace

extern "C" {
void kokkosp_init_library(int, std::uint64_t, std::uint32_t, void*) {}
void kokkosp_finalize_library() {
  std::vector<std::pair<std::string, Total>> rows(totals.begin(), totals.end());
  std::sort(rows.begin(), rows.end(),
            [](const auto& a, const auto& b) { return a.second.seconds > b.second.seconds; });
  double all = 0.0;
  for (const auto& r : rows)
    all += r.second.seconds;
  const char* path = std::getenv("KERNEL_TIMER_OUT");
  FILE* f = std::fopen(path ? path : "kernel_times.txt", "w");
  if (!f)
    return;
  std::fprintf(f, "# seconds share launches kernel (all kernels: %.4f s)\n", all);
  for (const auto& r : rows)
    std::fprintf(f, "%.4f %.4f %ld %s\n", r.second.seconds, r.second.seconds / all,
                 r.second.launches, r.first.c_str());
  std::fclose(f);
}
void kokkosp_begin_parallel_for(const char* name, std::uint32_t, std::uint64_t* id) {
  begin(name, id);
}
void kokkosp_end_parallel_for(std::uint64_t id) {
  end(id);
}
void kokkosp_begin_parallel_reduce(const char* name, std::uint32_t, std::uint64_t* id) {
  begin(name, id);
}
void kokkosp_end_parallel_reduce(std::uint64_t id) {
  end(id);
}
void kokkosp_begin_parallel_scan(const char* name, std::uint32_t, std::uint64_t* id) {
  begin(name, id);
}
void kokkosp_end_parallel_scan(std::uint64_t id) {
  end(id);
}
}
