#pragma once
// Reading a scene file: TOML syntax, then every key against the schema (unknown keys, types,
// ranges), then the rules between keys. Every message names the file, line and column (or the
// --set option) and the key; all messages of a phase are reported together.
#include "scene/scene.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace tensio {

class SceneError : public std::runtime_error {
public:
  explicit SceneError(std::vector<std::string> messages);
  const std::vector<std::string>& messages() const { return messages_; }

private:
  std::vector<std::string> messages_;
};

// overrides: "section.key=value" strings (the value in TOML syntax; a bare word is a string).
Scene load_scene(const std::string& file, const std::vector<std::string>& overrides = {});

} // namespace tensio
