#include "app/bench.hpp"

#include "app/instance.hpp"
#include "app/run_memory.hpp"
#include "app/summary.hpp"
#include "core/budget.hpp"
#include "kernels/constants.hpp"
#include "kernels/smoothing_kernels.hpp"
#include "scene/parse.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace tensio {
namespace {

// The case scaled to about `count` particles at its own spacing, in a domain twice its size.
std::vector<std::string> scaled(const Scene& s, double count) {
  const bool round = s.shape == "disk" || s.shape == "sphere";
  double half = 0.0;
  std::ostringstream shape, lo, hi;
  shape.precision(17);
  lo.precision(17);
  hi.precision(17);
  if (round) {
    half = s.dimension == 2 ? std::sqrt(count / pi) * s.dx
                            : std::cbrt(3.0 * count / (4.0 * pi)) * s.dx;
    shape << "geometry.radius=" << half;
  } else {
    half = 0.5 * (s.dimension == 2 ? std::sqrt(count) : std::cbrt(count)) * s.dx;
    shape << "geometry.size=[" << 2 * half << ", " << 2 * half
          << (s.dimension == 3 ? ", " + std::to_string(2 * half) : "") << "]";
  }
  lo << "domain.min=[";
  hi << "domain.max=[";
  for (int d = 0; d < s.dimension; ++d) {
    lo << (d ? ", " : "") << s.center[d] - 2 * half;
    hi << (d ? ", " : "") << s.center[d] + 2 * half;
  }
  lo << "]";
  hi << "]";
  return {shape.str(), lo.str(), hi.str(), "output.snapshots=false"};
}

// A Markdown table with a row per particle count and a column per key of the first result's
// `group` object, each cell value(that result's group, key) printed with format.
template <class Value>
void per_particle_count_table(std::ostringstream& md, const nlohmann::json& results,
                              const char* group, const char* format, Value value) {
  const auto& first = results[0][group];
  md << "| particles |";
  for (auto it = first.begin(); it != first.end(); ++it)
    md << " " << it.key() << " |";
  md << "\n|---|";
  for (auto it = first.begin(); it != first.end(); ++it)
    md << "---|";
  md << "\n";
  char cell[64];
  for (const auto& r : results) {
    md << "| " << r["particles"].get<int>() << " |";
    for (auto it = first.begin(); it != first.end(); ++it) {
      std::snprintf(cell, sizeof(cell), format, value(r[group], it.key()));
      md << " " << cell << " |";
    }
    md << "\n";
  }
}

std::string detection_markdown(const nlohmann::json& report) {
  std::ostringstream md;
  md << "# tensio bench --detection: " << report["case"].get<std::string>() << "\n\n"
     << "Device: " << report["device"].get<std::string>() << "; backend "
     << report["backend"].get<std::string>() << ", " << report["threads"].get<int>()
     << " threads. Seconds per evaluation of every particle (the paper's figure 2; kernel "
     << "summation and the combined schemes include the colour pass).\n\n";
  per_particle_count_table(md, report["results"], "seconds", "%.3e",
                           [](const nlohmann::json& seconds, const std::string& name) {
                             return seconds[name].get<double>();
                           });
  return md.str();
}

std::string markdown(const nlohmann::json& report) {
  std::ostringstream md;
  md << "# tensio bench: " << report["case"].get<std::string>() << "\n\n"
     << "Device: " << report["device"].get<std::string>() << "; backend "
     << report["backend"].get<std::string>() << ", " << report["threads"].get<int>()
     << " threads, Kokkos " << report["kokkos_version"].get<std::string>() << ".\n\n"
     << "| dim | particles | neighbours | particle-steps/s | pair interactions/s | step (ms) |\n"
     << "|---|---|---|---|---|---|\n";
  char line[256];
  for (const auto& r : report["results"]) {
    std::snprintf(
        line, sizeof(line), "| %d | %d | %.1f | %.3e | %.3e | %.3f |\n", r["dimension"].get<int>(),
        r["particles"].get<int>(), r["neighbours_per_particle"].get<double>(),
        r["particle_steps_per_second"].get<double>(), r["neighbour_pairs_per_second"].get<double>(),
        1e3 * r["step_seconds"].get<double>());
    md << line;
  }
  md << "\nThe steps above run as a run takes them, without stage timing (no fence between "
        "stages).\n\nPer step: kernel launches (parallel_for, parallel_reduce, parallel_scan), "
        "deep copies and fences, counted on one untimed step (fences: - where this Kokkos "
        "reports none):\n\n"
     << "| particles | launches | parallel_for | parallel_reduce | parallel_scan | deep copies | "
        "fences |\n|---|---|---|---|---|---|---|\n";
  for (const auto& r : report["results"]) {
    const auto& c = r["device_calls_per_step"];
    if (c.is_null())
      continue;
    md << "| " << r["particles"].get<int>() << " | " << c["kernel_launches"].get<long>() << " | "
       << c["parallel_for"].get<long>() << " | " << c["parallel_reduce"].get<long>() << " | "
       << c["parallel_scan"].get<long>() << " | " << c["deep_copy"].get<long>() << " | "
       << (c["fence"].is_null() ? std::string("-") : std::to_string(c["fence"].get<long>()))
       << " |\n";
  }
  md << "\nPer stage (particles per second), on as many steps again with every stage fenced and "
        "timed (run.stage_timing):\n\n";
  per_particle_count_table(md, report["results"], "stages", "%.2e",
                           [](const nlohmann::json& stages, const std::string& name) {
                             return stages.contains(name)
                                        ? stages[name]["particles_per_second"].get<double>()
                                        : 0.0;
                           });
  return md.str();
}

} // namespace

int run_bench(const BenchOptions& o) {
  nlohmann::json report = execution_json();
  report["device"] = compat::device_description();
  report["case"] = o.scene;
  report["overrides"] = o.overrides;
  report["results"] = nlohmann::json::array();
  for (double count : o.particles) {
    const Scene base = load_scene(o.scene, o.overrides);
    std::vector<std::string> overrides = o.overrides;
    for (const auto& s : scaled(base, count))
      overrides.push_back(s);
    const Scene scene = load_scene(o.scene, overrides);
    const Plan plan = make_plan(scene);
    check_budget(scene, estimate_budget(scene, plan, run_memory()));
    const InitialState initial = make_initial_state(scene);
    std::fprintf(stderr, "tensio bench: %s, %dD, %d particles, %d steps\n", o.scene.c_str(),
                 scene.dimension, initial.count, o.steps);
    if (o.detection) {
      report["results"].push_back(with_instance(scene, [&](auto dim, auto shape) {
        return bench_detection<decltype(dim)::value, decltype(shape)>(scene, initial, o.steps);
      }));
      continue;
    }
    const double c0 = sound_speed(scene, initial.max_speed);
    nlohmann::json r = with_instance(scene, [&](auto dim, auto shape) {
      return bench_case<decltype(dim)::value, decltype(shape)>(scene, plan, initial, c0, o.steps);
    });
    std::fprintf(stderr, "  %.3e particle-steps/s, %.3e pair interactions/s\n",
                 r["particle_steps_per_second"].get<double>(),
                 r["neighbour_pairs_per_second"].get<double>());
    report["results"].push_back(r);
  }
  const std::string md = o.detection ? detection_markdown(report) : markdown(report);
  if (o.out.empty()) {
    std::printf("%s", md.c_str());
    return 0;
  }
  write_json(o.out, report);
  const std::string md_path = o.out.substr(0, o.out.rfind('.')) + ".md";
  std::ofstream(md_path) << md;
  std::fprintf(stderr, "tensio bench: %s and %s\n", o.out.c_str(), md_path.c_str());
  return 0;
}

} // namespace tensio
