#pragma once
// Counts what a step asks of the device: kernel launches (parallel_for, parallel_reduce,
// parallel_scan), deep copies and fences, between the counter's construction and counts(),
// through the Kokkos Tools callbacks that a tools connector receives. On a GPU each launch is a
// kernel and each reduction into a host value, deep copy to the host or fence is a host sync.
// Kokkos 3.4 sends no fence events: there the fences read -1. `tensio bench` counts one untimed
// step with it. One counter at a time, and none while a Kokkos tool is loaded
// (KOKKOS_TOOLS_LIBS), whose callbacks it would replace: available() says so.
namespace tensio {

struct LaunchCounts {
  long parallel_for = 0;
  long parallel_reduce = 0;
  long parallel_scan = 0;
  long deep_copy = 0;
  long fence = -1; // -1: this Kokkos reports no fences
  long launches() const { return parallel_for + parallel_reduce + parallel_scan; }
};

class LaunchCounter {
public:
  LaunchCounter();
  ~LaunchCounter();
  LaunchCounter(const LaunchCounter&) = delete;
  LaunchCounter& operator=(const LaunchCounter&) = delete;

  LaunchCounts counts() const;
  // false while a Kokkos tool is loaded or another counter counts
  static bool available();
};

} // namespace tensio
