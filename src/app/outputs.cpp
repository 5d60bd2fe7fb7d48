#include "app/outputs.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

namespace tensio {

void clear_outputs(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const bool snapshot = name.rfind("particles_", 0) == 0 && entry.path().extension() == ".h5";
    if (snapshot || name == "particles.xdmf" || name == "checkpoint.h5" || name == "summary.json" ||
        name == "diagnostics.csv" || name == "walls.h5" || name == "walls.xdmf" ||
        name == "implicit_viscosity.csv")
      fs::remove(entry.path());
  }
}

std::string diagnostics_up_to(const std::filesystem::path& file, long step) {
  std::ifstream in(file);
  std::string line, kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (!header) {
      const long row_step = std::stol(line.substr(0, line.find(',')));
      if (row_step > step)
        break;
    }
    kept += line + "\n";
    header = false;
  }
  return kept;
}

SolverTotals solver_totals(const std::string& csv_rows) {
  SolverTotals t;
  std::istringstream in(csv_rows);
  std::string line;
  std::getline(in, line); // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');)
      cells.push_back(cell);
    t.add(std::stoi(cells.at(3)), std::stod(cells.at(4)));
  }
  return t;
}

void SolverTotals::add(int solve_iterations, double residual) {
  ++solves;
  iterations += solve_iterations;
  max_iterations = std::max(max_iterations, solve_iterations);
  max_residual = std::max(max_residual, residual);
}

} // namespace tensio
