#pragma once
// The fields of a run after its setup stages (binning, the equation of state, detection, normals,
// curvature, the forces), for tests that check what a run starts from.
#include "core/host_fields.hpp"
#include "core/plan.hpp"
#include "core/simulation.hpp"
#include "scene/initial_state.hpp"

namespace tensio::test {

enum class SetupFields { state, output }; // Simulation::state_fields or output_fields

template <int Dim>
HostFields after_setup(const Scene& scene, const InitialState& initial,
                       SetupFields which = SetupFields::state) {
  const Plan plan = make_plan(scene); // the simulation keeps a reference
  Simulation<Dim, smoothing::Spiky3> sim(scene, plan, sound_speed(scene, initial.max_speed));
  sim.load(initial);
  sim.run_setup();
  return which == SetupFields::state ? sim.state_fields() : sim.output_fields();
}

} // namespace tensio::test
