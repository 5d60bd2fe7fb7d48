#pragma once
// Reading the checkpoint a run restarts from, before anything is written: it must be of this
// case, of this scene's state keys (scene/resolved.hpp), dimension and kernel, with every state
// field of the run's shape.
#include "app/run_case.hpp"
#include "core/metrics.hpp"
#include "core/simulation_impl.hpp"
#include "io/checkpoint.hpp"
#include "scene/parse.hpp"
#include "scene/resolved.hpp"

#include <string>
#include <type_traits>
#include <vector>

namespace tensio {

// The checkpoint at file, checked against the scene and the run's fields; metrics resumes its
// series from it. Throws RefusedRun, SceneError or std::runtime_error naming the file.
template <int Dim, class Shape>
Checkpoint read_restart(Simulation<Dim, Shape>& sim, const Scene& scene, const std::string& file,
                        Metrics& metrics) {
  std::vector<FieldShape> shapes;
  sim.particles().for_each_state_field([&](const char* name, auto& view) {
    using View = std::decay_t<decltype(view)>;
    shapes.push_back({name, View::rank == 1 ? 1 : static_cast<int>(view.extent(1)),
                      std::is_same_v<typename View::non_const_value_type, int>});
  });
  std::vector<std::string> names;
  for (const auto& f : shapes)
    names.push_back(f.name);
  Checkpoint resumed = read_checkpoint(file, names);
  if (resumed.case_name != scene.name)
    throw RefusedRun(file + ": the checkpoint is of case '" + resumed.case_name +
                     "', not of this scene ('" + scene.name + "')");
  const auto mismatches = restart_mismatches(scene, resumed.scene, file);
  if (!mismatches.empty())
    throw SceneError(mismatches);
  if (resumed.dimension != Dim || resumed.kernel != Shape::name)
    throw std::runtime_error(file + ": the checkpoint's dimension or kernel (" +
                             std::to_string(resumed.dimension) + "D, " + resumed.kernel +
                             ") contradicts its own scene");
  check_state_shapes(resumed, shapes, file);
  if (scene.integrate)
    metrics.resume(resumed.history, resumed.history_labels);
  return resumed;
}

} // namespace tensio
