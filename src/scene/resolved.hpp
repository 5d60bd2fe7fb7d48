#pragma once
// The scene values that define the state a checkpoint holds, resolved (defaults filled in,
// presets expanded into their ingredients): a restart must match every one. The run controls
// (run.*, output.*) and case.description may change at a restart; case.name is compared on its
// own.
#include "scene/scene.hpp"

#include <string>
#include <utility>
#include <vector>

namespace tensio {

using ResolvedKeys = std::vector<std::pair<std::string, std::string>>;

ResolvedKeys state_keys(const Scene& scene);
// As "key = value" lines, and back.
std::string to_text(const ResolvedKeys& keys);
ResolvedKeys from_text(const std::string& text);
// One message for each state key whose value differs from the checkpoint's (named by
// checkpoint), with where the scene sets it.
std::vector<std::string> restart_mismatches(const Scene& scene, const std::string& checkpoint_keys,
                                            const std::string& checkpoint);

} // namespace tensio
