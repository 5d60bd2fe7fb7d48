#pragma once
// Running a validated scene: the output directory, the step loop with its outputs, checkpoints
// and progress, and the summary. Instantiated once per dimension and kernel.
#include "core/plan.hpp"
#include "scene/initial_state.hpp"
#include "scene/scene.hpp"

#include <stdexcept>
#include <string>

namespace tensio {

struct RunOptions {
  std::string out_dir;
  std::string restart; // a checkpoint to continue from, or empty
  bool quiet = false;
  bool overwrite = false; // replace the results already in out_dir
};

// A run refused before anything is written: an output directory that holds other results, a
// checkpoint of another scene. Exit status 2, as for a scene error.
class RefusedRun : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

enum ExitStatus : int { exit_completed = 0, exit_error = 1, exit_bad_input = 2, exit_unstable = 3 };

template <int Dim, class Shape>
int run_case(const Scene& scene, const Plan& plan, const InitialState& initial, double c0,
             const RunOptions& options);

// Picks the instance for the scene's dimension and kernel.
int dispatch_run(const Scene& scene, const Plan& plan, const InitialState& initial, double c0,
                 const RunOptions& options);

} // namespace tensio
