#pragma once
// checkpoint.h5: the state fields exactly as in memory (in their current sorted order), the time
// and step, the output schedule, the snapshot index, what the run has accumulated beyond the
// state (the diagnostics series, the solver totals, the energy budget) and the resolved scene,
// so that --restart continues a run with results bitwise identical to a run that was never
// interrupted, and refuses a scene that is not the checkpoint's. Every dataset carries a
// Fletcher32 checksum, and the numbers and texts outside the datasets are in a checksummed one
// too (all but the wall time so far, which only the summary reads): a corrupted checkpoint is an
// error, never a restart.
#include "core/host_fields.hpp"
#include "io/snapshots.hpp"

#include <string>
#include <vector>

namespace tensio {

struct Checkpoint {
  std::string case_name;
  std::string kernel;
  std::string scene; // the resolved state keys, one "key = value" a line (scene/resolved.hpp)
  int dimension = 2;
  long step = 0;
  double time = 0.0;
  double next_output = 0.0;
  double next_diagnostics = 0.0;
  double next_checkpoint = 0.0;
  double output_interval = 0.0;
  double diagnostics_interval = 0.0;
  double checkpoint_interval = 0.0;
  double wall_seconds = 0.0; // of the run so far
  double kinetic_energy_limit = -1.0;
  double correction_fallbacks_max = 0.0;
  // the implicit viscous solves so far: count, iterations summed, most iterations, largest residual
  double solves = 0.0, solver_iterations = 0.0, solver_max_iterations = 0.0,
         solver_max_residual = 0.0;
  std::vector<SnapshotEntry> snapshots;
  HostFields state;
  // the diagnostics series (core/metrics.hpp) and the energy budget: datasets named history_*,
  // whose values, sums of every particle's, may differ in their last bits between thread counts
  HostFields history;
  std::vector<std::string> history_labels;
};

// What a state field must be: its name, its components and whether it holds integers.
struct FieldShape {
  std::string name;
  int components = 1;
  bool integral = false;
};

// Writes to path atomically (a temporary file renamed over the old checkpoint).
void write_checkpoint(const std::string& path, const Checkpoint& checkpoint);
// Throws std::runtime_error naming the path when the file is not a Tensio checkpoint, or is one
// whose checksums do not match.
Checkpoint read_checkpoint(const std::string& path, const std::vector<std::string>& field_names);
// Throws std::runtime_error naming the path unless every state field has its shape and all hold
// the same number of particles.
void check_state_shapes(const Checkpoint& checkpoint, const std::vector<FieldShape>& shapes,
                        const std::string& path);

} // namespace tensio
