#pragma once
// The plan: from a validated scene, the ordered stages it needs and the fields they use.
// A scene without time integration has no step stages; a scene without viscosity has no viscous
// term; stages that a scene does not need are simply not in its plan.
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace tensio {

enum class StageId {
  binning,
  time_step,
  kick,
  continuity_density,
  drift,
  state_check,
  equation_of_state,
  momentum,
};

struct Stage {
  StageId id;
  std::string name;   // as in the stage timers and the summary
  std::string detail; // the model or the terms it evaluates
};

struct Plan {
  std::vector<Stage> setup; // once, before the first step
  std::vector<Stage> step;  // every step, in this order
  std::vector<std::string> fields;

  bool has_field(const std::string& name) const;
  // One line per stage, as printed at start and by --dry-run.
  std::string describe() const;
};

Plan make_plan(const Scene& scene);

} // namespace tensio
