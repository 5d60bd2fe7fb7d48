#include "app/summary.hpp"

#include "core/reference_pressure.hpp"

#include "kernels/built_kernels.hpp"
#include "kernels/compat.hpp"

#include <filesystem>
#include <fstream>

namespace tensio {

nlohmann::json plan_json(const Plan& plan) {
  const auto stages = [](const std::vector<Stage>& list) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& s : list)
      a.push_back({{"stage", s.name}, {"detail", s.detail}});
    return a;
  };
  std::vector<std::string> fields = {"id", "x", "v", "a", "rho", "m"};
  for (const auto& f : plan.fields)
    fields.push_back(f.name);
  return {{"setup", stages(plan.setup)}, {"step", stages(plan.step)}, {"fields", fields}};
}

nlohmann::json execution_json() {
  const int v = KOKKOS_VERSION;
  return {{"backend", Kokkos::DefaultExecutionSpace::name()},
          {"threads", compat::concurrency()},
          {"kernels", smoothing::built_kernel_list},
          {"kokkos_version", std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." +
                                 std::to_string(v % 100)}};
}

nlohmann::json make_summary(const Scene& s, const Plan& plan, const RunRecord& run,
                            const nlohmann::json& metrics) {
  nlohmann::json j;
  j["case"] = s.name;
  j["description"] = s.description;
  j["scene_file"] = s.file;
  j["overrides"] = s.overrides;
  j["dimension"] = s.dimension;
  j["kernel"] = {{"name", s.kernel},
                 {"h", s.h},
                 {"support_radius", s.support_radius},
                 {"support_over_dx", s.support_over_dx}};
  j["dx"] = s.dx;
  j["neighbours"] = {{"skin_over_dx", s.skin_over_dx}, {"list_builds", run.list_builds}};
  // the equation of state's background pressure: p_ref under the balanced force, else 0
  j["fluid"] = {{"rho0", s.rho0},
                {"mu", s.mu},
                {"sigma", s.sigma},
                {"background_pressure", reference_pressure(s)}};
  j["surface_tension"] = {{"method", s.surface_tension.method}};
  const std::vector<double> centre(s.center.begin(), s.center.begin() + s.dimension);
  j["geometry"] = {{"shape", s.shape}, {"center", centre}};
  if (s.shape == "disk" || s.shape == "sphere")
    j["geometry"]["radius"] = s.radius;
  else
    j["geometry"]["size"] = std::vector<double>(s.size.begin(), s.size.begin() + s.dimension);
  j["c0"] = run.c0;
  j["particles"] = run.particles;
  j["steps"] = run.steps;
  j["t_end"] = run.time;
  j["t_end_requested"] = s.t_end;
  j["wall_seconds"] = run.wall_seconds_total;
  j["particle_steps_per_second"] = run.wall_seconds > 0.0 ? static_cast<double>(run.steps_here) *
                                                                run.particles / run.wall_seconds
                                                          : 0.0;
  j.update(execution_json());
  const double steps = run.steps_here > 0 ? static_cast<double>(run.steps_here) : 1.0;
  j["ranks"] = {{"count", run.ranks.count},
                {"mpi", run.ranks.library},
                {"threads_per_rank", compat::concurrency()},
                {"migration_seconds_per_step", run.ranks.migration_seconds / steps},
                {"halo_seconds_per_step", run.ranks.halo_seconds / steps},
                {"halo_values_per_step", run.ranks.halo_values / steps},
                {"halo_exchanges_per_step", static_cast<double>(run.ranks.halo_exchanges) / steps},
                {"ghosts", run.ranks.ghosts},
                {"migrated", run.ranks.migrated},
                {"rebalances", run.ranks.rebalances},
                {"device_buffers", run.ranks.device_buffers},
                {"empty", run.ranks.empty}};
  j["plan"] = plan_json(plan);
  nlohmann::json stages = nlohmann::json::object();
  if (run.stage_times)
    for (const auto& [name, seconds] : run.stage_times->entries())
      stages[name] = seconds;
  j["stage_seconds"] = stages;
  j["status"] = run.status;
  if (run.failure.failed)
    j["failure"] = {{"step", run.failure.step},
                    {"time", run.failure.time},
                    {"reason", run.failure.reason},
                    {"particle_id", run.failure.particle_id},
                    {"position", run.failure.position}};
  if (!run.restarted_from.empty())
    j["restarted_from"] = run.restarted_from;
  j["metrics"] = metrics;
  return j;
}

void write_json(const std::string& path, const nlohmann::json& j) {
  {
    std::ofstream out(path + ".part");
    out << j.dump(2) << "\n";
  }
  std::filesystem::rename(path + ".part", path);
}

} // namespace tensio
