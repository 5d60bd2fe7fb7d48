#pragma once
// summary.json: what ran (case, plan, backend, threads), how long (wall and per-stage seconds),
// how it ended (status, and where an unstable run stopped) and what it measured (metrics).
#include "core/plan.hpp"
#include "core/simulation.hpp"
#include "scene/scene.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace tensio {

struct RunRecord {
  int particles = 0;
  long steps = 0;      // steps taken in total, restarts included
  long steps_here = 0; // steps taken by this process
  double time = 0.0;
  double wall_seconds = 0.0;       // of this process's step loop
  double wall_seconds_total = 0.0; // restarts included
  double c0 = 0.0;
  std::string status; // "completed" or "unstable"
  Failure failure;
  std::string restarted_from;
  long list_builds = 0; // binnings that sorted and built the neighbour lists, in this process
  const StageTimes* stage_times = nullptr;
  // The processes (MPI ranks) and what their exchanges cost: the most of any rank, per step.
  struct Ranks {
    int count = 1;
    std::string library = "none";
    double migration_seconds = 0.0; // rebuilding the decomposition: migration and ghosts
    double halo_seconds = 0.0;      // refreshing the ghosts' fields
    double halo_values = 0.0;       // values a rank sent to refresh them
    long halo_exchanges = 0;        // refreshes of the ghosts (each one MPI_Alltoallv)
    int ghosts = 0;                 // at the last rebuild
    long migrated = 0;              // particles that moved to another rank, over the run
    long rebalances = 0;            // builds of the lists that moved the slabs' edges
    bool device_buffers = false;    // halos exchanged from device memory (CUDA- or ROCm-aware)
    int empty = 0;                  // ranks that owned no particle at the end
  } ranks;
};

nlohmann::json plan_json(const Plan& plan);
nlohmann::json make_summary(const Scene& scene, const Plan& plan, const RunRecord& run,
                            const nlohmann::json& metrics);
// Backend and threads as Kokkos reports them.
nlohmann::json execution_json();
void write_json(const std::string& path, const nlohmann::json& j);

} // namespace tensio
