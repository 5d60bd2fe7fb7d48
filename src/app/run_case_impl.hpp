#pragma once
// Definition of run_case; included only by the generated instantiation files.
#include "app/output_schedule.hpp"
#include "app/outputs.hpp"
#include "app/progress.hpp"
#include "app/run_case.hpp"
#include "app/summary.hpp"
#include "core/metrics.hpp"
#include "core/simulation_impl.hpp"
#include "io/checkpoint.hpp"
#include "io/snapshots.hpp"
#include "scene/parse.hpp"
#include "scene/resolved.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>

namespace tensio {

namespace detail {

template <int Dim>
Observation observe(const diagnostics::Totals<Dim>& t, long step, double time, double dt,
                    const char* limit) {
  Observation o;
  o.step = step;
  o.time = time;
  o.dt = dt;
  o.dt_limit = limit;
  o.mass = t.mass;
  o.kinetic_energy = t.kinetic_energy;
  o.max_speed = t.max_speed;
  for (int d = 0; d < Dim; ++d) {
    o.center_of_mass[d] = t.center_of_mass[d];
    o.lower[d] = t.lower[d];
    o.upper[d] = t.upper[d];
  }
  return o;
}

} // namespace detail

template <int Dim, class Shape>
int run_case(const Scene& scene, const Plan& plan, const InitialState& initial, double c0,
             const RunOptions& options) {
  namespace fs = std::filesystem;
  const fs::path dir(options.out_dir);
  Simulation<Dim, Shape> sim(scene, plan, c0);
  Checkpoint resumed;
  Metrics metrics(scene);
  const bool restarting = !options.restart.empty();
  if (restarting) {
    std::vector<FieldShape> shapes;
    sim.particles().for_each_state_field([&](const char* name, auto& view) {
      using View = std::decay_t<decltype(view)>;
      shapes.push_back({name, View::rank == 1 ? 1 : static_cast<int>(view.extent(1)),
                        std::is_same_v<typename View::non_const_value_type, int>});
    });
    std::vector<std::string> names;
    for (const auto& f : shapes)
      names.push_back(f.name);
    resumed = read_checkpoint(options.restart, names);
    if (resumed.case_name != scene.name)
      throw RefusedRun(options.restart + ": the checkpoint is of case '" + resumed.case_name +
                       "', not of this scene ('" + scene.name + "')");
    const auto mismatches = restart_mismatches(scene, resumed.scene, options.restart);
    if (!mismatches.empty())
      throw SceneError(mismatches);
    if (resumed.dimension != Dim || resumed.kernel != Shape::name)
      throw std::runtime_error(options.restart + ": the checkpoint's dimension or kernel (" +
                               std::to_string(resumed.dimension) + "D, " + resumed.kernel +
                               ") contradicts its own scene");
    check_state_shapes(resumed, shapes, options.restart);
    if (scene.integrate)
      metrics.resume(resumed.history, resumed.history_labels);
  }
  // everything above only read: from here on the output directory is the run's
  claim_output_dir(dir, scene.name, restarting, options.overwrite);

  if (restarting) {
    sim.load(resumed.state, initial, resumed.time, resumed.step);
    sim.resume_history(resumed.kinetic_energy_limit,
                       static_cast<int>(resumed.correction_fallbacks_max));
  } else {
    sim.load(initial);
  }
  sim.run_setup(restarting);

  SnapshotWriter snapshots(dir.string(), Dim);
  // diagnostics.csv: the rows of the series so far (a restart writes the checkpoint's again),
  // then one a row as they come; flushed at every checkpoint
  std::ofstream csv((dir / "diagnostics.csv").string());
  csv << metrics.csv_rows();
  OutputSchedule outputs(0.0, scene.output_interval);
  OutputSchedule diagnostic_rows(0.0, scene.diagnostics_interval);
  OutputSchedule checkpoints(scene.checkpoint_interval, scene.checkpoint_interval);
  double wall_before = 0.0;
  if (restarting) {
    snapshots.resume(resumed.snapshots);
    // the schedule continues where it was, unless the restart changes an interval: then it
    // starts again at the first multiple of the new interval after the restart time
    const auto continue_at = [&](double next, double old_interval, double interval) {
      return OutputSchedule(
          old_interval == interval ? next : OutputSchedule::first_after(resumed.time, interval),
          interval);
    };
    outputs = continue_at(resumed.next_output, resumed.output_interval, scene.output_interval);
    diagnostic_rows = continue_at(resumed.next_diagnostics, resumed.diagnostics_interval,
                                  scene.diagnostics_interval);
    checkpoints = continue_at(resumed.next_checkpoint, resumed.checkpoint_interval,
                              scene.checkpoint_interval);
    wall_before = resumed.wall_seconds;
  }
  // implicit viscosity: one row per step, and the totals for the summary
  std::ofstream solver_csv;
  SolverTotals solver;
  if (plan.has_stage(StageId::implicit_viscosity)) {
    const fs::path file = dir / "implicit_viscosity.csv";
    // the rows before the restart: from the directory of the checkpoint, which may be another
    const std::string kept =
        restarting ? rows_up_to(fs::path(options.restart).parent_path() / "implicit_viscosity.csv",
                                resumed.step)
                   : "";
    if (restarting) {
      solver.solves = static_cast<long>(resumed.solves);
      solver.iterations = static_cast<long>(resumed.solver_iterations);
      solver.max_iterations = static_cast<int>(resumed.solver_max_iterations);
      solver.max_residual = resumed.solver_max_residual;
    }
    solver_csv.open(file.string());
    solver_csv << (kept.empty() ? "step,t,dt,cg_iterations,relative_residual\n" : kept);
  }
  long logged_solves = 0;
  const auto log_solve = [&]() { // only after a step whose solve ran
    if (!solver_csv.is_open() || sim.viscous_solves() == logged_solves)
      return;
    logged_solves = sim.viscous_solves();
    const auto& r = sim.viscous_solve();
    solver.add(r.iterations, r.residual);
    char row[160];
    std::snprintf(row, sizeof row, "%ld,%.10g,%.10g,%d,%.6g\n",
                  sim.steps() + (sim.failure().failed ? 1 : 0),
                  sim.failure().failed ? sim.failure().time : sim.time(), sim.last_dt(),
                  r.iterations, r.residual);
    solver_csv << row;
  };
  long last_row_step = restarting ? metrics.last_step() : -1;
  const auto observe_now = [&]() {
    last_row_step = sim.steps();
    const Observation o =
        detail::observe(sim.totals(), sim.steps(), sim.time(), sim.last_dt(), sim.last_dt_limit());
    if (!metrics.needs_fields())
      return metrics.observe(o, nullptr);
    const HostFields fields = sim.output_fields();
    return metrics.observe(o, &fields);
  };
  const auto write_snapshot = [&]() {
    if (!scene.snapshots)
      return;
    sim.run_output_stages();
    HostFields fields = sim.output_fields();
    if (scene.has_walls())
      fields.push_back(sim.wall_positions());
    metrics.annotate_snapshot(fields);
    if (scene.has_walls())
      fields.erase(std::find_if(fields.begin(), fields.end(),
                                [](const HostField& f) { return f.name == "wall_x"; }));
    snapshots.write(fields, sim.steps(), sim.time());
  };
  if (scene.has_walls() && scene.snapshots)
    write_static_particles(dir.string(), "walls", sim.wall_positions(), Dim);
  const auto start = std::chrono::steady_clock::now();
  const auto wall = [&]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  bool checkpoint_written = false; // by this run: a stop before the first one has none to keep
  const auto write_checkpoint_now = [&]() {
    checkpoint_written = true;
    // the rows up to the checkpoint are on disk before it: a kill after it loses none
    csv.flush();
    if (solver_csv.is_open())
      solver_csv.flush();
    Checkpoint c;
    c.case_name = scene.name;
    c.kernel = Shape::name;
    c.scene = to_text(state_keys(scene));
    c.kinetic_energy_limit = sim.energy_budget();
    c.correction_fallbacks_max = sim.correction_fallbacks_max();
    c.solves = static_cast<double>(solver.solves);
    c.solver_iterations = static_cast<double>(solver.iterations);
    c.solver_max_iterations = solver.max_iterations;
    c.solver_max_residual = solver.max_residual;
    c.history = metrics.history(c.history_labels);
    c.dimension = Dim;
    c.step = sim.steps();
    c.time = sim.time();
    c.next_output = outputs.next();
    c.next_diagnostics = diagnostic_rows.next();
    c.next_checkpoint = checkpoints.next();
    c.output_interval = scene.output_interval;
    c.diagnostics_interval = scene.diagnostics_interval;
    c.checkpoint_interval = scene.checkpoint_interval;
    c.wall_seconds = wall_before + wall();
    c.snapshots = snapshots.entries();
    c.state = sim.state_fields();
    write_checkpoint((dir / "checkpoint.h5").string(), c);
  };

  if (!scene.integrate) {
    csv << observe_now() << "\n";
    write_snapshot();
  } else if (!restarting) {
    if (diagnostic_rows.due(sim.time()))
      csv << observe_now() << "\n";
    if (outputs.due(sim.time()))
      write_snapshot();
  }

  const long first_step = sim.steps();
  long last_snapshot_step =
      scene.snapshots && !snapshots.entries().empty() ? snapshots.entries().back().step : -1;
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
    log_solve();
    if (sim.failure().failed)
      break;
    if (diagnostic_rows.due(sim.time()))
      csv << observe_now() << "\n";
    if (outputs.due(sim.time())) {
      write_snapshot();
      last_snapshot_step = sim.steps();
    }
    if (checkpoints.due(sim.time()))
      write_checkpoint_now();
    progress.update(sim.steps(), sim.time(), sim.last_dt());
  }
  progress.finish();
  const double seconds = wall();
  const bool failed = sim.failure().failed;
  if (!failed && scene.integrate) {
    if (last_row_step != sim.steps())
      csv << observe_now() << "\n";
    if (last_snapshot_step != sim.steps())
      write_snapshot();
    write_checkpoint_now();
  }
  csv.close();
  if (solver_csv.is_open()) {
    solver_csv.close();
    metrics.record("implicit_viscosity_solves", static_cast<double>(solver.solves));
    metrics.record("implicit_viscosity_mean_iterations",
                   solver.solves > 0 ? static_cast<double>(solver.iterations) / solver.solves
                                     : 0.0);
    metrics.record("implicit_viscosity_max_iterations", solver.max_iterations);
    metrics.record("implicit_viscosity_max_residual", solver.max_residual);
  }
  if (plan.has_stage(StageId::surface_delta))
    metrics.record("surface_delta_coefficient", sim.delta_coefficient());
  if (scene.normalise_gradient)
    metrics.record("kernel_gradient_scale", sim.gradient_scale());
  if (plan.has_stage(StageId::correction_matrix) || plan.has_stage(StageId::interface_analysis)) {
    metrics.record("correction_matrix_fallbacks", sim.correction_fallbacks());
    metrics.record("correction_matrix_fallbacks_max", sim.correction_fallbacks_max());
  }

  RunRecord record;
  record.particles = sim.count();
  record.steps = sim.steps();
  record.steps_here = sim.steps() - first_step;
  record.time = sim.time();
  record.wall_seconds = seconds;
  record.wall_seconds_total = wall_before + seconds;
  record.c0 = c0;
  record.status = failed ? "unstable" : "completed";
  record.failure = sim.failure();
  record.restarted_from = options.restart;
  record.stage_times = &sim.stage_times();
  HostFields final_fields;
  if (metrics.needs_fields()) {
    sim.run_output_stages();
    final_fields = sim.output_fields();
    if (scene.has_walls())
      final_fields.push_back(sim.wall_positions());
  }
  if (!scene.integrate) // a geometry-only plan's work is its analysis
    record.wall_seconds = record.wall_seconds_total = wall_before + wall();
  write_json((dir / "summary.json").string(),
             make_summary(scene, plan, record, metrics.summary(&final_fields)));

  if (failed) {
    const auto& f = sim.failure();
    std::ostringstream where;
    for (std::size_t d = 0; d < f.position.size(); ++d)
      where << (d ? ", " : "") << f.position[d];
    const std::string particle = f.particle_id < 0 ? ""
                                                   : " (particle " + std::to_string(f.particle_id) +
                                                         " at (" + where.str() + ") m)";
    std::fprintf(stderr,
                 "tensio: unstable at step %ld, t = %.6e s: %s%s; the last good %s kept in %s%s\n",
                 f.step, f.time, f.reason.c_str(), particle.c_str(),
                 checkpoint_written ? "snapshot and checkpoint are" : "snapshot is",
                 dir.string().c_str(), checkpoint_written ? "" : " (no checkpoint was due yet)");
    return exit_unstable;
  }
  if (!options.quiet)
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
