#pragma once
// Housekeeping of a run's output directory.
#include <filesystem>
#include <string>

namespace tensio {

// Makes dir ready for a run of case_name, before anything is written, or throws RefusedRun:
// - a missing or empty directory is used (made);
// - one that holds results (tensio's files, the report and plots of tools/plot_run.py) is
//   refused, unless the run restarts the same case (the results are continued, the .part files
//   of a killed run removed) or overwrite is
//   given: then the directory is cleared entirely, which is refused where it also holds files
//   that are not results.
void claim_output_dir(const std::filesystem::path& dir, const std::string& case_name,
                      bool restarting, bool overwrite);
// The rows of an earlier csv up to `step`, header included (a restart continues it).
std::string rows_up_to(const std::filesystem::path& file, long step);

// The implicit viscous solves of a run (the rows of implicit_viscosity.csv): how many, their
// iterations summed, the most, and the largest residual; a checkpoint keeps them.
struct SolverTotals {
  long solves = 0;
  long iterations = 0;
  int max_iterations = 0;
  double max_residual = 0.0;
  void add(int solve_iterations, double residual);
};

} // namespace tensio
