#pragma once
// Definition of bench_case; included only by the generated instantiation files.
#include "app/bench.hpp"
#include "app/launch_counter.hpp"
#include "core/simulation_impl.hpp"

#include <chrono>

namespace tensio {

template <int Dim, class Shape>
nlohmann::json bench_case(const Scene& scene, const Plan& plan, const InitialState& initial,
                          double c0, int steps) {
  Simulation<Dim, Shape> sim(scene, plan, c0);
  sim.load(initial);
  sim.run_setup();
  sim.run_step(); // warm-up: first allocations and first touch of the memory
  // the steps as a run takes them, without stage timing (no fence between stages)
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < steps && !sim.failure().failed; ++s)
    sim.run_step();
  Kokkos::fence();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double pairs =
      diagnostics::neighbour_pairs<Dim>(sim.neighbors(), sim.particles().x, sim.count());
  const double n = sim.count();
  // one more step, untimed, with its launches, deep copies and fences counted
  nlohmann::json device_calls = nullptr;
  if (LaunchCounter::available() && !sim.failure().failed) {
    LaunchCounter counter;
    sim.run_step();
    Kokkos::fence();
    const LaunchCounts c = counter.counts();
    device_calls = {{"kernel_launches", c.launches()},
                    {"parallel_for", c.parallel_for},
                    {"parallel_reduce", c.parallel_reduce},
                    {"parallel_scan", c.parallel_scan},
                    {"deep_copy", c.deep_copy}};
    device_calls["fence"] = c.fence >= 0 ? nlohmann::json(c.fence) : nlohmann::json(nullptr);
  }
  // as many steps again with every stage fenced and timed, for the breakdown
  sim.time_stages();
  for (int s = 0; s < steps && !sim.failure().failed; ++s)
    sim.run_step();
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& [name, total] : sim.stage_times().entries()) {
    const double per_step = total / steps;
    stages[name] = {{"seconds_per_step", per_step},
                    {"particles_per_second", per_step > 0.0 ? n / per_step : 0.0}};
  }
  return {{"dimension", Dim},
          {"particles", sim.count()},
          {"steps", steps},
          {"status", sim.failure().failed ? "unstable" : "completed"},
          {"neighbours_per_particle", pairs / n},
          {"step_seconds", seconds / steps},
          {"particle_steps_per_second", n * steps / seconds},
          // one interaction = one (i, j) pair visited by one neighbour loop
          {"neighbour_pairs_per_second", pairs * steps / seconds},
          // per step: null where a Kokkos tool is loaded (or, for fences, Kokkos 3.4)
          {"device_calls_per_step", device_calls},
          {"stages", stages}};
}

template <int Dim, class Shape>
nlohmann::json bench_detection(const Scene& scene, const InitialState& initial, int steps) {
  // the fields of the dam break's detection analysis, whose kernels are timed one by one here
  Plan plan;
  plan.setup = {{StageId::binning, "binning", ""}};
  plan.output = {
      {StageId::detection_analysis, "detection_analysis", "", {}, detection_analysis_fields()}};
  derive_fields(plan);
  Simulation<Dim, Shape> sim(scene, plan, 1.0);
  sim.load(initial);
  sim.run_setup();
  auto& p = sim.particles();
  const smoothing::Kernel<Shape, Dim> kernel = scene_kernel<Dim, Shape>(scene);
  const InterfaceModel model = interface_parameters(scene);
  const walls::WallSet<Dim> no_walls{};
  const int n = p.n;
  const auto time = [&](auto&& work) {
    work(); // warm-up
    Kokkos::fence();
    const auto start = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s)
      work();
    Kokkos::fence();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / steps;
  };
  const auto& f = sim.analysis_fields().detection;
  equation_of_state::volumes(p.m, p.rho, f.volume, n);
  // kernel summation and the combined scheme need the colour: their costs include that pass,
  // with the pairs' W_ij it reads
  PairKernel pairs;
  const double colour_seconds = time([&] {
    pair_kernel::values(sim.neighbors(), kernel, p.x, true, pairs, n);
    colour::smoothed_colour(sim.neighbors(), pairs, kernel, f.volume, f.colour, n);
  });
  nlohmann::json seconds;
  for (std::size_t k = 0; k < std::size(detection::analysed); ++k) {
    const auto& d = detection::analysed[k];
    InterfaceModel m = model;
    m.combined_with = d.combined_with;
    const bool uses_colour =
        d.method == DetectionMethod::kernel_summation || d.method == DetectionMethod::combined;
    seconds[d.name] = (uses_colour ? colour_seconds : 0.0) + time([&] {
                        detect_surface<Dim>(d.method, m, sim.neighbors(), p.x, no_walls, f.colour,
                                            f.candidate, f.surface[k], f.cover, n);
                      });
  }
  return {{"dimension", Dim}, {"particles", n}, {"repetitions", steps}, {"seconds", seconds}};
}

} // namespace tensio
