#include "core/simulation.hpp"

namespace tensio {

void StageTimes::add(const std::string& name, double seconds) {
  for (auto& [stage, total] : entries_)
    if (stage == name) {
      total += seconds;
      return;
    }
  entries_.emplace_back(name, seconds);
}

} // namespace tensio
