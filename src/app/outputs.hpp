#pragma once
// Housekeeping of a run's output directory.
#include <filesystem>
#include <string>

namespace tensio {

// Removes the outputs of an earlier run, so that no stale snapshot stays in the directory.
void clear_outputs(const std::filesystem::path& dir);
// The rows of an earlier diagnostics.csv up to `step`, header included (a restart continues it).
std::string diagnostics_up_to(const std::filesystem::path& file, long step);

// The implicit viscous solves of a run's implicit_viscosity.csv rows (step, t, dt, cg_iterations,
// relative_residual; header included): how many, their iterations summed, the most, and the
// largest residual.
struct SolverTotals {
  long solves = 0;
  long iterations = 0;
  int max_iterations = 0;
  double max_residual = 0.0;
  void add(int solve_iterations, double residual);
};
SolverTotals solver_totals(const std::string& csv_rows);

} // namespace tensio
