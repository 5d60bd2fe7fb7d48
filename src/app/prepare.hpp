#pragma once
// A scene made ready to run or to check: read and validated, planned, its budget checked, and
// then its lattice made (run) or only counted (check, which allocates no lattice). Every refusal
// is a SceneError naming the file, line and key.
#include "core/budget.hpp"
#include "core/plan.hpp"
#include "scene/initial_state.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace tensio {

struct Prepared {
  Scene scene;
  Plan plan;
  Budget budget;
  InitialState initial; // empty unless the lattice was made
  long particles = 0;   // of the liquid, counted on the lattice
  double c0 = 0.0;
};

enum class Lattice { count, make };

Prepared prepare(const std::string& file, const std::vector<std::string>& overrides,
                 const Memory& memory, Lattice lattice);

} // namespace tensio
