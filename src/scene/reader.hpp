#pragma once
// The scene file's reader: TOML syntax, then every key against the schema (unknown keys, types,
// ranges, choices), the --set overrides included, then typed access to the keys and the list of
// errors that the section readers (src/scene/sections.hpp) add to. Every message names where the
// key was written (file:line:column or the --set option). toml++ stays inside reader.cpp.
#include "scene/scene.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tensio {

// A number as messages print it (12 significant digits).
std::string format_number(double v);

class Reader {
public:
  Reader(std::string file, std::vector<std::string> overrides);
  ~Reader();

  // Reads and checks the file and the overrides; throws SceneError with every message.
  void parse();

  const std::string& text() const;
  int dimension() const;
  bool has(const std::string& path) const;
  const std::string& where(const std::string& path) const;
  // Where each key of the scene was written (file:line:column or --set key=value).
  std::map<std::string, std::string> locations() const;

  // A checked key's value, or the schema's default where the scene does not give the key (the
  // default must be a literal: see default_number in schema.hpp).
  double number(const std::string& path) const;
  long integer(const std::string& path) const;
  bool boolean(const std::string& path) const;
  std::string string(const std::string& path) const;
  Vec3 vector(const std::string& path) const;
  // A checked key's value, or fallback where the scene does not give the key: for the defaults
  // that follow from other keys, which the schema documents as a rule.
  double number_or(const std::string& path, double fallback) const;
  long integer_or(const std::string& path, long fallback) const;
  bool boolean_or(const std::string& path, bool fallback) const;
  std::string string_or(const std::string& path, const std::string& fallback) const;
  Vec3 vector_or(const std::string& path, const Vec3& fallback) const;

  // An error about one key: "where: key: message".
  void fail(const std::string& path, const std::string& message);
  // An error about two keys that cannot be used together.
  void fail_pair(const std::string& a, const std::string& b, const std::string& message);
  // Throws SceneError with every error so far, if there is one.
  void throw_if_failed() const;

private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace tensio
