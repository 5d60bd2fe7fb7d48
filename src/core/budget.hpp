#pragma once
// What a scene will cost, from its geometry and plan alone, before anything is allocated: the
// particles of the liquid (its volume over dx^d) and of the walls, the cells of the neighbour
// grid, and the memory of the plan's fields, the grid and the neighbour list. `check`, `run` and
// `bench` refuse a scene over run.max_particles, over the memory, or with a grid too large, as a
// scene error naming the key (exit 2), so that no input exhausts the machine.
#include "core/plan.hpp"
#include "scene/scene.hpp"

#include <string>

namespace tensio {

// The memory a run's fields live in: the device's for CUDA and HIP, else the host's.
struct Memory {
  double bytes = 0.0;
  std::string where; // "host" or "device"
};
// The host's physical memory.
Memory host_memory();

struct Budget {
  double particles = 0.0;      // the liquid's: counted for boxes, from the volume for round bodies
  double wall_particles = 0.0; // exact
  double lattice_points = 0.0; // of the box about the body that the Cartesian lattice visits
  double grid_cells = 0.0;     // of one neighbour grid over the domain
  double neighbours = 0.0;     // per particle in the bulk (within r_c)
  double bytes_per_particle = 0.0;
  double bytes = 0.0;          // every field, the grids and the neighbour lists
  double snapshot_bytes = 0.0; // one snapshot file
  double max_particles = 0.0;  // the limit in force: run.max_particles, or fitted to memory
  Memory memory;

  double total_particles() const { return particles + wall_particles; }
};

// particles: the liquid's count once the lattice is counted; below 0, estimated from the geometry.
Budget estimate_budget(const Scene& scene, const Plan& plan, const Memory& memory,
                       double particles = -1.0);
// Throws SceneError, naming the key and where it was written, when the scene is over its budget.
void check_budget(const Scene& scene, const Budget& budget);
// One line for the run's header: the estimate and the limit.
std::string describe(const Budget& budget);

} // namespace tensio
