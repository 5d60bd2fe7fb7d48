#pragma once
// checkpoint.h5: the state fields exactly as in memory (in their current sorted order), the time
// and step, the output schedule and the snapshot index, so that --restart continues a run with
// results bitwise identical to a run that was never interrupted.
#include "core/host_fields.hpp"
#include "io/snapshots.hpp"

#include <string>
#include <vector>

namespace tensio {

struct Checkpoint {
  std::string case_name;
  std::string kernel;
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
  std::vector<SnapshotEntry> snapshots;
  HostFields state;
};

// Writes to path atomically (a temporary file renamed over the old checkpoint).
void write_checkpoint(const std::string& path, const Checkpoint& checkpoint);
// Throws std::runtime_error naming the path when the file is not a Tensio checkpoint.
Checkpoint read_checkpoint(const std::string& path, const std::vector<std::string>& field_names);

} // namespace tensio
