#pragma once
// `tensio bench`: the throughput of every stage of a case's plan, and of the whole step, for
// particle counts from 1e4 to 1e6: particles per second and neighbour interactions per second,
// with the backend, device and thread count, as JSON and as a Markdown table.
#include "core/plan.hpp"
#include "scene/initial_state.hpp"
#include "scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tensio {

struct BenchOptions {
  std::string scene; // the case to scale
  std::vector<std::string> overrides;
  std::vector<double> particles; // target counts
  int steps = 20;                // timed steps per count (after one untimed warm-up step)
  std::string out;               // JSON path; the Markdown table goes beside it
  bool detection = false;        // time the detection methods instead of the plan's stages
};

// One particle count: the case's setup and `steps` steps, timed per stage.
template <int Dim, class Shape>
nlohmann::json bench_case(const Scene& scene, const Plan& plan, const InitialState& initial,
                          double c0, int steps);

// One particle count: each detection method on the case's initial particles (the paper's
// figure 2), `steps` repetitions each.
template <int Dim, class Shape>
nlohmann::json bench_detection(const Scene& scene, const InitialState& initial, int steps);

int run_bench(const BenchOptions& options);

} // namespace tensio
