#include "app/outputs.hpp"

#include "app/run_case.hpp"
#include "io/hdf5_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

namespace tensio {

namespace {

// Whether a directory entry is one of a run's results.
bool is_result(const std::filesystem::path& entry) {
  const std::string name = entry.filename().string();
  const std::string base = name.size() > 5 && name.compare(name.size() - 5, 5, ".part") == 0
                               ? name.substr(0, name.size() - 5)
                               : name;
  if (base.rfind("particles_", 0) == 0 && std::filesystem::path(base).extension() == ".h5")
    return true;
  for (const char* r :
       {"particles.xdmf", "checkpoint.h5", "summary.json", "diagnostics.csv", "walls.h5",
        "walls.xdmf", "implicit_viscosity.csv", "report.md", "plots", "particles.gif"})
    if (base == r)
      return true;
  return false;
}

// The case whose results a directory holds: from its summary, else its checkpoint.
std::string case_in(const std::filesystem::path& dir) {
  try {
    std::ifstream in(dir / "summary.json");
    if (in) {
      const auto summary = nlohmann::json::parse(in);
      if (summary.contains("case"))
        return summary["case"].get<std::string>();
    }
  } catch (const std::exception&) {
  }
  try {
    if (std::filesystem::exists(dir / "checkpoint.h5"))
      return Hdf5File::open((dir / "checkpoint.h5").string()).text("case");
  } catch (const std::exception&) {
  }
  return "";
}

} // namespace

void claim_output_dir(const std::filesystem::path& dir, const std::string& case_name,
                      bool restarting, bool overwrite) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error))
    throw RefusedRun(dir.string() + ": is a file, not an output directory");
  if (!fs::exists(dir, error)) {
    fs::create_directories(dir);
    return;
  }
  std::vector<std::string> results, others;
  for (const auto& entry : fs::directory_iterator(dir))
    (is_result(entry.path()) ? results : others).push_back(entry.path().filename().string());
  if (results.empty())
    return;
  std::sort(results.begin(), results.end());
  std::sort(others.begin(), others.end());
  const std::string held = case_in(dir);
  const std::string whose = held.empty() ? "a run" : "case '" + held + "'";
  const std::string listed = results.front() + (results.size() > 1 ? ", ..." : "");
  if (restarting && !overwrite) {
    if (held.empty() || held == case_name) {
      // what a killed run left half written is written again
      for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().extension() == ".part")
          fs::remove(entry.path());
      return;
    }
    throw RefusedRun(dir.string() + " holds the results of " + whose + " (" + listed +
                     "), not of '" + case_name + "': restart into another --out");
  }
  if (!overwrite)
    throw RefusedRun(dir.string() + " holds the results of " + whose + " (" + listed +
                     "): pass --overwrite to replace them (the directory is cleared), or choose "
                     "another --out");
  if (!others.empty())
    throw RefusedRun(dir.string() + " holds files that are not results (" + others.front() +
                     (others.size() > 1 ? ", ..." : "") +
                     "): --overwrite clears only a results directory; choose another --out");
  for (const auto& entry : fs::directory_iterator(dir))
    fs::remove_all(entry.path());
}

std::string rows_up_to(const std::filesystem::path& file, long step) {
  std::ifstream in(file);
  std::string line, kept;
  bool header = true;
  while (std::getline(in, line)) {
    if (!header) {
      // a row cut short by a kill ends the rows that count
      const auto comma = line.find(',');
      if (comma == std::string::npos || comma == 0 ||
          line.find_first_not_of("0123456789") != comma || std::stol(line.substr(0, comma)) > step)
        break;
    }
    kept += line + "\n";
    header = false;
  }
  return kept;
}

void SolverTotals::add(int solve_iterations, double residual) {
  ++solves;
  iterations += solve_iterations;
  max_iterations = std::max(max_iterations, solve_iterations);
  max_residual = std::max(max_residual, residual);
}

} // namespace tensio
