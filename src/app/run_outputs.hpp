#pragma once
// What a run writes while it steps, in its output directory: the diagnostics rows
// (diagnostics.csv), the snapshots (HDF5 and the XDMF index), the checkpoints, the implicit
// viscous solves (implicit_viscosity.csv) and the walls, each on its schedule (a restart
// continues the schedules and the files of its checkpoint).
#include "app/output_schedule.hpp"
#include "app/outputs.hpp"
#include "core/metrics.hpp"
#include "core/simulation_impl.hpp"
#include "io/checkpoint.hpp"
#include "io/snapshots.hpp"
#include "scene/resolved.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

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
class RunOutputs {
public:
  // Opens the files of a run in dir, which claim_output_dir has made the run's; resumed is the
  // checkpoint of a restart (read from restart_file) or null. The wall clock starts here.
  RunOutputs(const std::filesystem::path& dir, const Scene& scene, const Plan& plan,
             Simulation<Dim, Shape>& sim, Metrics& metrics, const Checkpoint* resumed,
             const std::string& restart_file)
      : dir_(dir), scene_(scene), sim_(sim), metrics_(metrics),
        snapshots_(dir.string(), Dim, parallel::root()), outputs_(0.0, scene.output_interval),
        diagnostic_rows_(0.0, scene.diagnostics_interval),
        checkpoints_(scene.checkpoint_interval, scene.checkpoint_interval),
        last_row_step_(resumed ? metrics.last_step() : -1) {
    // diagnostics.csv: the rows of the series so far (a restart writes the checkpoint's again),
    // then one a row as they come; flushed at every checkpoint
    // On several ranks every rank computes the same rows and snapshots (from the gathered fields),
    // and the first writes them.
    if (parallel::root())
      csv_.open((dir / "diagnostics.csv").string());
    csv_ << metrics.csv_rows();
    if (resumed) {
      snapshots_.resume(resumed->snapshots);
      // the schedule continues where it was, unless the restart changes an interval: then it
      // starts again at the first multiple of the new interval after the restart time
      const auto continue_at = [&](double next, double old_interval, double interval) {
        return OutputSchedule(
            old_interval == interval ? next : OutputSchedule::first_after(resumed->time, interval),
            interval);
      };
      outputs_ = continue_at(resumed->next_output, resumed->output_interval, scene.output_interval);
      diagnostic_rows_ = continue_at(resumed->next_diagnostics, resumed->diagnostics_interval,
                                     scene.diagnostics_interval);
      checkpoints_ = continue_at(resumed->next_checkpoint, resumed->checkpoint_interval,
                                 scene.checkpoint_interval);
      wall_before_ = resumed->wall_seconds;
    }
    if (plan.has_stage(StageId::implicit_viscosity))
      open_solver_log(resumed, restart_file);
    if (scene.has_walls() && scene.snapshots && parallel::root())
      write_static_particles(dir.string(), "walls", sim.wall_positions(), Dim);
    start_ = std::chrono::steady_clock::now();
  }

  // The outputs at the start: a geometry-only scene's one row and snapshot, or the first ones
  // due of a run that is not a restart.
  void begin(bool restarting) {
    if (!scene_.integrate) {
      write_row();
      write_snapshot();
    } else if (!restarting) {
      if (diagnostic_rows_.due(sim_.time()))
        write_row();
      if (outputs_.due(sim_.time()))
        write_snapshot();
    }
    last_snapshot_step_ =
        scene_.snapshots && !snapshots_.entries().empty() ? snapshots_.entries().back().step : -1;
  }

  // The row of the step's implicit viscous solve, where one ran (also in a step that failed).
  void log_solve() {
    if (!solves_logged_ || sim_.viscous_solves() == logged_solves_)
      return;
    logged_solves_ = sim_.viscous_solves();
    const auto& r = sim_.viscous_solve();
    solver_.add(r.iterations, r.residual);
    char row[160];
    std::snprintf(row, sizeof row, "%ld,%.10g,%.10g,%d,%.6g\n",
                  sim_.steps() + (sim_.failure().failed ? 1 : 0),
                  sim_.failure().failed ? sim_.failure().time : sim_.time(), sim_.last_dt(),
                  r.iterations, r.residual);
    solver_csv_ << row;
  }

  // The outputs due after a step that completed.
  void after_step() {
    if (diagnostic_rows_.due(sim_.time()))
      write_row();
    if (outputs_.due(sim_.time())) {
      write_snapshot();
      last_snapshot_step_ = sim_.steps();
    }
    if (checkpoints_.due(sim_.time()))
      save_checkpoint();
  }

  // The end: a run that completed gets its last row, snapshot and checkpoint; the files are
  // closed and the solver totals recorded in the metrics.
  void finish(bool failed) {
    if (!failed && scene_.integrate) {
      if (last_row_step_ != sim_.steps())
        write_row();
      if (last_snapshot_step_ != sim_.steps())
        write_snapshot();
      save_checkpoint();
    }
    csv_.close();
    if (!solves_logged_)
      return;
    solver_csv_.close();
    metrics_.record("implicit_viscosity_solves", static_cast<double>(solver_.solves));
    metrics_.record("implicit_viscosity_mean_iterations",
                    solver_.solves > 0 ? static_cast<double>(solver_.iterations) / solver_.solves
                                       : 0.0);
    metrics_.record("implicit_viscosity_max_iterations", solver_.max_iterations);
    metrics_.record("implicit_viscosity_max_residual", solver_.max_residual);
  }

  // Seconds since the outputs were opened, and of the runs before a restart.
  double wall() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  double wall_before() const { return wall_before_; }
  // Whether this run wrote a checkpoint (a stop before the first one has none to keep).
  bool checkpoint_written() const { return checkpoint_written_; }

private:
  void open_solver_log(const Checkpoint* resumed, const std::string& restart_file) {
    namespace fs = std::filesystem;
    // the rows before the restart: from the directory of the checkpoint, which may be another
    const std::string kept =
        resumed ? rows_up_to(fs::path(restart_file).parent_path() / "implicit_viscosity.csv",
                             resumed->step)
                : "";
    if (resumed) {
      solver_.solves = static_cast<long>(resumed->solves);
      solver_.iterations = static_cast<long>(resumed->solver_iterations);
      solver_.max_iterations = static_cast<int>(resumed->solver_max_iterations);
      solver_.max_residual = resumed->solver_max_residual;
    }
    solves_logged_ = true; // on every rank; the file on the first
    if (!parallel::root())
      return;
    solver_csv_.open((dir_ / "implicit_viscosity.csv").string());
    solver_csv_ << (kept.empty() ? "step,t,dt,cg_iterations,relative_residual\n" : kept);
  }

  void write_row() {
    last_row_step_ = sim_.steps();
    const Observation o = detail::observe(sim_.totals(), sim_.steps(), sim_.time(), sim_.last_dt(),
                                          sim_.last_dt_limit());
    if (!metrics_.needs_fields()) {
      csv_ << metrics_.observe(o, nullptr) << "\n";
      return;
    }
    const HostFields fields = sim_.output_fields();
    csv_ << metrics_.observe(o, &fields) << "\n";
  }

  void write_snapshot() {
    if (!scene_.snapshots)
      return;
    sim_.run_output_stages();
    HostFields fields = sim_.output_fields();
    if (scene_.has_walls())
      fields.push_back(sim_.wall_positions());
    metrics_.annotate_snapshot(fields);
    if (scene_.has_walls())
      fields.erase(std::find_if(fields.begin(), fields.end(),
                                [](const HostField& f) { return f.name == "wall_x"; }));
    snapshots_.write(fields, sim_.steps(), sim_.time());
  }

  void save_checkpoint() {
    checkpoint_written_ = true;
    // the rows up to the checkpoint are on disk before it: a kill after it loses none
    csv_.flush();
    if (solver_csv_.is_open())
      solver_csv_.flush();
    Checkpoint c;
    c.case_name = scene_.name;
    c.kernel = Shape::name;
    c.scene = to_text(state_keys(scene_));
    c.kinetic_energy_limit = sim_.energy_budget();
    c.correction_fallbacks_max = sim_.correction_fallbacks_max();
    c.solves = static_cast<double>(solver_.solves);
    c.solver_iterations = static_cast<double>(solver_.iterations);
    c.solver_max_iterations = solver_.max_iterations;
    c.solver_max_residual = solver_.max_residual;
    c.history = metrics_.history(c.history_labels);
    c.dimension = Dim;
    c.step = sim_.steps();
    c.time = sim_.time();
    c.next_output = outputs_.next();
    c.next_diagnostics = diagnostic_rows_.next();
    c.next_checkpoint = checkpoints_.next();
    c.output_interval = scene_.output_interval;
    c.diagnostics_interval = scene_.diagnostics_interval;
    c.checkpoint_interval = scene_.checkpoint_interval;
    c.wall_seconds = wall_before_ + wall();
    c.snapshots = snapshots_.entries();
    c.state = sim_.state_fields();
    if (parallel::root())
      write_checkpoint((dir_ / "checkpoint.h5").string(), c);
  }

  std::filesystem::path dir_;
  const Scene& scene_;
  Simulation<Dim, Shape>& sim_;
  Metrics& metrics_;
  SnapshotWriter snapshots_;
  std::ofstream csv_;
  OutputSchedule outputs_, diagnostic_rows_, checkpoints_;
  double wall_before_ = 0.0;
  std::ofstream solver_csv_;
  SolverTotals solver_;
  long logged_solves_ = 0;
  bool solves_logged_ = false;
  long last_row_step_;
  long last_snapshot_step_ = -1;
  bool checkpoint_written_ = false;
  std::chrono::steady_clock::time_point start_;
};

} // namespace tensio
