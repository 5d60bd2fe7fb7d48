#pragma once
// The memory a run's fields will live in: the GPU's for a device backend, else the host's.
#include "core/budget.hpp"
#include "kernels/compat.hpp"

namespace tensio {

inline Memory run_memory() {
  const double device = compat::device_memory_bytes();
  return device > 0.0 ? Memory{device, "device"} : host_memory();
}

} // namespace tensio
