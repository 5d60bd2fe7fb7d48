#include "app/outputs.hpp"

#include <fstream>

namespace tensio {

void clear_outputs(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const bool snapshot = name.rfind("particles_", 0) == 0 && entry.path().extension() == ".h5";
    if (snapshot || name == "particles.xdmf" || name == "checkpoint.h5" || name == "summary.json" ||
        name == "diagnostics.csv" || name == "walls.h5" || name == "walls.xdmf")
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

} // namespace tensio
