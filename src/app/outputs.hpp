#pragma once
// Housekeeping of a run's output directory.
#include <filesystem>
#include <string>

namespace tensio {

// Removes the outputs of an earlier run, so that no stale snapshot stays in the directory.
void clear_outputs(const std::filesystem::path& dir);
// The rows of an earlier diagnostics.csv up to `step`, header included (a restart continues it).
std::string diagnostics_up_to(const std::filesystem::path& file, long step);

} // namespace tensio
