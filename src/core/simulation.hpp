#pragma once
// The stepper: runs the plan's stages on the particles, stage by stage, with a timer per stage.
// One instance per (dimension, kernel) pair, made once when the run starts; inside the stages
// nothing is virtual.
#include "core/analysis_fields.hpp"
#include "core/host_fields.hpp"
#include "core/interface_stages.hpp"
#include "core/neighbor_grid.hpp"
#include "core/particles.hpp"
#include "core/plan.hpp"
#include "core/step_fields.hpp"
#include "kernels/continuity.hpp"
#include "kernels/diagnostics.hpp"
#include "kernels/equation_of_state.hpp"
#include "kernels/implicit_viscosity.hpp"
#include "kernels/integration.hpp"
#include "kernels/momentum.hpp"
#include "kernels/pair_kernel.hpp"
#include "kernels/shifting.hpp"
#include "kernels/state_check.hpp"
#include "kernels/time_step.hpp"
#include "kernels/walls.hpp"
#include "kernels/wetting.hpp"
#include "parallel/gather.hpp"
#include "parallel/halo.hpp"
#include "scene/initial_state.hpp"
#include "scene/scene.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tensio {

// Why and where a run stopped early.
struct Failure {
  bool failed = false;
  long step = 0;
  double time = 0.0;
  std::string reason;
  int particle_id = -1;
  std::vector<double> position;
};

// Seconds per stage name, in the order the stages first ran.
class StageTimes {
public:
  void add(const std::string& name, double seconds);
  const std::vector<std::pair<std::string, double>>& entries() const { return entries_; }

private:
  std::vector<std::pair<std::string, double>> entries_;
};

template <int Dim, class Shape>
class Simulation {
public:
  Simulation(const Scene& scene, const Plan& plan, double c0);

  void load(const InitialState& initial);
  // Restores a checkpoint's state fields; time and step come with them.
  void load(const HostFields& state, const InitialState& initial, double time, long step);
  // The setup stages; a restart skips those that add to the acceleration (Stage::accelerates),
  // which the checkpoint holds.
  void run_setup(bool restarted = false);
  void run_step();
  // The stages that prepare a snapshot (the plan's output list).
  void run_output_stages();

  double time() const { return time_; }
  long steps() const { return steps_; }
  double last_dt() const { return dt_; }
  const char* last_dt_limit() const { return dt_limit_; }
  const Failure& failure() const { return failure_; }
  // Seconds per stage, with stage timing (run.stage_timing, or time_stages); empty without.
  const StageTimes& stage_times() const { return times_; }
  void time_stages() { timed_ = true; }
  // The run's particles, on all ranks.
  int count() const { return count_; }
  // The particles this rank computes (count() on one rank).
  int owned() const { return particles_.owned; }
  double sound_speed() const { return eos_.c0; }
  // lambda of the surface delta: the scene's, or computed (surface_tension.normalise_delta)
  double delta_coefficient() const { return interface_.lambda; }
  // the factor of kernel.normalise_gradient (1 without it)
  double gradient_scale() const { return kernel_.gradient_norm / kernel_.norm; }
  // Particles whose correction matrix fell back to the identity: at the last evaluation, and the
  // most at any one evaluation.
  int correction_fallbacks() const { return fallbacks_; }
  int correction_fallbacks_max() const { return fallbacks_max_; }
  // What the run accumulates beyond its state fields, which a checkpoint keeps: the kinetic
  // energy budget (set at the first state check; -1 before) and the most fallbacks so far.
  double energy_budget() const { return kinetic_energy_limit_; }
  void resume_history(double kinetic_energy_limit, int correction_fallbacks_max) {
    kinetic_energy_limit_ = kinetic_energy_limit;
    fallbacks_max_ = correction_fallbacks_max;
  }

  // The last step's implicit viscous solve (with viscosity.integration = "implicit").
  const implicit_viscosity::Report& viscous_solve() const { return viscous_solve_; }
  long viscous_solves() const { return viscous_solves_; }

  // The state and output fields of every particle on the host (on several ranks: gathered on
  // each, in the order of the ids).
  HostFields state_fields();
  HostFields output_fields();
  // Over the particles of all ranks.
  diagnostics::Totals<Dim> totals() const;
  // The decomposition of a run on several ranks (inactive on one).
  const parallel::Halo<Dim>& halo() const { return halo_; }
  // This rank alone runs the simulation, whole, as on one rank (before load): a helper run.
  void run_locally() { halo_.local(); }
  Particles<Dim>& particles() { return particles_; }
  // The plan's derived fields, typed (bound when the particles are loaded).
  const StepFields<Dim>& fields() const { return fields_; }
  // The analysis stages' fields (bound when the plan has the stage; empty Views otherwise).
  const InterfaceAnalysisFields<Dim>& analysis_fields() const { return analysis_; }
  // The liquid's neighbour list, as the last binning left it.
  const NeighborList& neighbors() const { return grid_.neighbors(); }
  // The kernel of its pairs at the last force evaluation (where the plan has the pair_kernel
  // stage).
  const PairKernel& pair_kernel() const { return pairs_; }
  // How many times the binning has sorted the particles and built the lists (every binning
  // without a Verlet skin).
  long list_builds() const { return list_builds_; }
  // Wall particle positions (empty without walls).
  HostField wall_positions() const;

private:
  void bin();
  void interface_stage(StageId id);
  void bind_fields();
  void load_walls(const InitialState& initial);
  // the Tait density of p = 0 or of the Laplace pressure (geometry.initial_pressure)
  double initial_density() const;
  void run_stages(const std::vector<Stage>& stages);
  void run_stage(const Stage& stage);
  void check_state();
  // The particle a state check stopped the run for, chosen alike on every rank.
  Failure culprit(const state_check::Finding& found) const;
  void solve_viscosity();
  // the halo's collectives for reproducible sums: the identity on one rank
  reproducible::SumRanks sum_ranks() const;
  // On several ranks: the ghosts' copies of what a stage reads, refreshed where a stage since the
  // last refresh has written it, and which fields a stage leaves stale.
  void update_ghosts(const Stage& stage);
  void mark_written(const Stage& stage);
  template <class F>
  void for_owned_fields(bool output, F&& f);

  const Scene& scene_;
  const Plan& plan_;
  smoothing::Kernel<Shape, Dim> kernel_;
  equation_of_state::Tait eos_;
  momentum::Terms<Dim> terms_;
  time_step::Limits limits_;
  InterfaceModel interface_;
  wetting::ContactAngle contact_angle_; // walls.contact_angle, for the wall adhesion
  double diffusion_ = 0.0;              // delta h c0 of the density diffusion
  Vec<Dim> domain_lo_, domain_hi_;
  Particles<Dim> particles_;
  int count_ = 0; // on all ranks
  parallel::Halo<Dim> halo_;
  std::vector<std::string> fresh_; // the fields whose ghost copies are current
  StepFields<Dim> fields_;
  InterfaceAnalysisFields<Dim> analysis_;
  NeighborGrid<Dim> grid_;
  // W_ij and F_ij of the liquid's list at the last force evaluation (the pair_kernel stage)
  PairKernel pairs_;
  walls::WallSet<Dim> walls_;
  CellGrid<Dim> wall_grid_; // the wall particles' cells (binned once)
  NeighborListStorage<Dim> wall_neighbors_{"wall_neighbours"};
  NeighborListStorage<Dim> liquid_neighbors_{"liquid_neighbours"};
  implicit_viscosity::ViscousSystem<Dim, Shape> viscous_system_;
  implicit_viscosity::Report viscous_solve_;
  long viscous_solves_ = 0;
  StageTimes times_;
  bool timed_ = false; // fence and time every stage
  Failure failure_;
  double kinetic_energy_limit_ = -1.0; // set at the first state check
  // The last state check's largest speed and acceleration, for the next time step, and with a
  // Verlet skin the largest displacement since the last binning, for the next binning.
  struct Maxima {
    double max_speed = 0.0;
    double max_acceleration = 0.0;
    double max_displacement = 0.0;
    bool valid = false; // none yet (before the first check, and after a restart)
  } survey_;
  bool binned_restored_ = false; // the binned positions are a checkpoint's: bin from them
  long list_builds_ = 0;
  double time_ = 0.0;
  double dt_ = 0.0;
  const char* dt_limit_ = "";
  long steps_ = 0;
  int fallbacks_ = 0;
  int fallbacks_max_ = 0;
};

} // namespace tensio
