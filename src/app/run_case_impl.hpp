#pragma once
// Definition of run_case; included only by the generated instantiation files.
#include "app/outputs.hpp"
#include "app/progress.hpp"
#include "app/restart.hpp"
#include "app/run_case.hpp"
#include "app/run_outputs.hpp"
#include "app/summary.hpp"
#include "core/metrics.hpp"
#include "core/simulation_impl.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace tensio {

namespace detail {

// What the setup computed once, in the summary's metrics.
template <int Dim, class Shape>
void record_setup(const Scene& scene, const Plan& plan, const Simulation<Dim, Shape>& sim,
                  Metrics& metrics) {
  if (plan.has_stage(StageId::surface_delta))
    metrics.record("surface_delta_coefficient", sim.delta_coefficient());
  if (scene.normalise_gradient)
    metrics.record("kernel_gradient_scale", sim.gradient_scale());
  if (plan.has_stage(StageId::correction_matrix) || plan.has_stage(StageId::interface_analysis)) {
    metrics.record("correction_matrix_fallbacks", sim.correction_fallbacks());
    metrics.record("correction_matrix_fallbacks_max", sim.correction_fallbacks_max());
  }
}

// The line on stderr of a run that stopped as unstable: the step, time, reason and particle,
// and what was kept.
inline void report_unstable(const Failure& f, bool checkpoint_written, const std::string& dir) {
  std::ostringstream where;
  for (std::size_t d = 0; d < f.position.size(); ++d)
    where << (d ? ", " : "") << f.position[d];
  const std::string particle = f.particle_id < 0 ? ""
                                                 : " (particle " + std::to_string(f.particle_id) +
                                                       " at (" + where.str() + ") m)";
  std::fprintf(stderr,
               "tensio: unstable at step %ld, t = %.6e s: %s%s; the last good %s kept in %s%s\n",
               f.step, f.time, f.reason.c_str(), particle.c_str(),
               checkpoint_written ? "snapshot and checkpoint are" : "snapshot is", dir.c_str(),
               checkpoint_written ? "" : " (no checkpoint was due yet)");
}

// Makes the output directory the run's, on the first rank; every rank learns whether it could.
inline void claim_on_root(const std::filesystem::path& dir, const Scene& scene, bool restarting,
                          bool overwrite) {
  std::string refused;
  if (parallel::root()) {
    try {
      claim_output_dir(dir, scene.name, restarting, overwrite);
    } catch (const RefusedRun& e) {
      refused = e.what();
    }
  }
  if (parallel::max(refused.empty() ? 0.0 : 1.0) == 0.0)
    return;
  throw RefusedRun(parallel::root() ? refused : "");
}

} // namespace detail

template <int Dim, class Shape>
int run_case(const Scene& scene, const Plan& plan, const InitialState& initial, double c0,
             const RunOptions& options) {
  const std::filesystem::path dir(options.out_dir);
  Simulation<Dim, Shape> sim(scene, plan, c0);
  Metrics metrics(scene);
  const bool restarting = !options.restart.empty();
  Checkpoint resumed;
  if (restarting)
    resumed = read_restart(sim, scene, options.restart, metrics);
  // everything above only read: from here on the output directory is the run's
  detail::claim_on_root(dir, scene, restarting, options.overwrite);

  if (restarting) {
    sim.load(resumed.state, initial, resumed.time, resumed.step);
    sim.resume_history(resumed.kinetic_energy_limit,
                       static_cast<int>(resumed.correction_fallbacks_max));
  } else {
    sim.load(initial);
  }
  sim.run_setup(restarting);

  RunOutputs<Dim, Shape> outputs(dir, scene, plan, sim, metrics, restarting ? &resumed : nullptr,
                                 options.restart);
  outputs.begin(restarting);
  const long first_step = sim.steps();
  if (restarting && !options.quiet &&
      (sim.time() >= scene.t_end || (scene.max_steps > 0 && sim.steps() >= scene.max_steps)))
    std::fprintf(stderr,
                 "tensio: the checkpoint is at step %ld, t = %.6e s, where the run ends: no step "
                 "to take; its outputs are completed\n",
                 sim.steps(), sim.time());
  Progress progress(sim.time(), scene.t_end, sim.count(), options.quiet);
  while (scene.integrate && sim.time() < scene.t_end &&
         (scene.max_steps == 0 || sim.steps() < scene.max_steps)) {
    sim.run_step();
    outputs.log_solve();
    if (sim.failure().failed)
      break;
    outputs.after_step();
    progress.update(sim.steps(), sim.time(), sim.last_dt());
  }
  progress.finish();
  const double seconds = outputs.wall();
  const bool failed = sim.failure().failed;
  outputs.finish(failed);
  detail::record_setup(scene, plan, sim, metrics);

  RunRecord record;
  record.particles = sim.count();
  record.steps = sim.steps();
  record.steps_here = sim.steps() - first_step;
  record.time = sim.time();
  record.wall_seconds = seconds;
  record.wall_seconds_total = outputs.wall_before() + seconds;
  record.c0 = c0;
  record.status = failed ? "unstable" : "completed";
  record.failure = sim.failure();
  record.restarted_from = options.restart;
  record.list_builds = sim.list_builds();
  record.stage_times = &sim.stage_times();
  HostFields final_fields;
  if (metrics.needs_fields()) {
    sim.run_output_stages();
    final_fields = sim.output_fields();
    if (scene.has_walls())
      final_fields.push_back(sim.wall_positions());
  }
  if (!scene.integrate) // a geometry-only plan's work is its analysis
    record.wall_seconds = record.wall_seconds_total = outputs.wall_before() + outputs.wall();
  record.ranks.count = parallel::size();
  record.ranks.library = parallel::library();
  record.ranks.migration_seconds = parallel::max(sim.halo().migration_seconds());
  record.ranks.halo_seconds = parallel::max(sim.halo().refresh_seconds());
  record.ranks.halo_values = parallel::max(sim.halo().halo_values_sent());
  record.ranks.ghosts = static_cast<int>(parallel::max(static_cast<double>(sim.halo().ghosts())));
  record.ranks.migrated = parallel::sum(sim.halo().migrated());
  record.ranks.rebalances = sim.halo().rebalances();
  record.ranks.device_buffers = sim.halo().device_buffers();
  record.ranks.halo_exchanges = sim.halo().refreshes();
  record.ranks.empty = static_cast<int>(parallel::sum(sim.owned() == 0 ? 1L : 0L));
  const auto summary = make_summary(scene, plan, record, metrics.summary(&final_fields));
  if (parallel::root())
    write_json((dir / "summary.json").string(), summary);

  if (failed) {
    if (parallel::root())
      detail::report_unstable(sim.failure(), outputs.checkpoint_written(), dir.string());
    return exit_unstable;
  }
  if (!options.quiet && parallel::root())
    std::fprintf(stderr,
                 "tensio: %s completed: %ld steps, t = %.6e s, %.2f s wall, %.3e "
                 "particle-steps/s; outputs in %s\n",
                 scene.name.c_str(), sim.steps(), sim.time(), seconds,
                 seconds > 0.0 ? static_cast<double>(record.steps_here) * sim.count() / seconds
                               : 0.0,
                 dir.string().c_str());
  return exit_completed;
}

} // namespace tensio
