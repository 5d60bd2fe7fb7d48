#pragma once
// Running a validated scene: the output directory, the step loop with its outputs, checkpoints
// and progress, and the summary. Instantiated once per dimension and kernel.
#include "core/plan.hpp"
#include "scene/initial_state.hpp"
#include "scene/scene.hpp"

#include <string>

namespace tensio {

struct RunOptions {
  std::string out_dir;
  std::string restart; // a checkpoint to continue from, or empty
  bool quiet = false;
};

enum ExitStatus : int { exit_completed = 0, exit_error = 1, exit_bad_input = 2, exit_unstable = 3 };

template <int Dim, class Shape>
int run_case(const Scene& scene, const Plan& plan, const InitialState& initial, double c0,
             const RunOptions& options);

// Picks the instance for the scene's dimension and kernel.
int dispatch_run(const Scene& scene, const Plan& plan, const InitialState& initial, double c0,
                 const RunOptions& options);

} // namespace tensio
