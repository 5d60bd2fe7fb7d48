#pragma once
// Scenes for tests, written from text to a temporary file and loaded like any scene file.
#include "scene/parse.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace tensio::test {

// One directory per test process: CTest runs the tests of this program in parallel processes,
// which must not overwrite each other's scene files.
inline std::string write_scene(const std::string& name, const std::string& text) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("tensio_tests_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / (name + ".toml");
  std::ofstream(path) << text;
  return path.string();
}

inline Scene scene_from_text(const std::string& name, const std::string& text,
                             const std::vector<std::string>& overrides = {}) {
  return load_scene(write_scene(name, text), overrides);
}

// The messages of a scene that must fail, joined; a test failure where it is accepted.
inline std::string errors_of(const std::string& name, const std::string& text,
                             const std::vector<std::string>& overrides = {}) {
  try {
    scene_from_text(name, text, overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << " was accepted";
  return "";
}

// A scene that must fail with a message holding `fragment` (e.g. the two keys it names).
inline void expect_refused(const std::string& name, const std::string& text,
                           const std::vector<std::string>& overrides, const std::string& fragment) {
  const std::string e = errors_of(name, text, overrides);
  EXPECT_NE(e.find(fragment), std::string::npos) << name << ": " << e;
}

} // namespace tensio::test
