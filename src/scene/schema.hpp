#pragma once
// The scene keys: one table that the parser checks against and that the documentation
// (cases/README.md, `tensio keys`) is generated from, so the two cannot drift apart.
#include <limits>
#include <string>
#include <vector>

namespace tensio {

enum class ValueType { number, integer, boolean, string, vector };

struct Bound {
  double value = 0.0;
  bool inclusive = true;
  bool active = false;
};

struct KeySpec {
  std::string path; // section.key
  ValueType type = ValueType::number;
  std::string unit;         // SI unit, empty when dimensionless
  std::string default_text; // as documented; "required" when the key has no default
  std::string doc;
  std::vector<std::string> choices; // allowed strings (or integers, as text)
  Bound lower, upper;               // for numbers, integers and each vector component
};

const std::vector<KeySpec>& scene_keys();
const KeySpec* find_key(const std::string& path);
// The closest known key to a misspelt one, or "" when none is close.
std::string closest_key(const std::string& path);
std::string type_name(ValueType type);
// A key's allowed values, comma-separated.
std::string choices_text(const KeySpec& k);
// The Markdown table of all keys, as committed in cases/README.md.
std::string keys_markdown();

} // namespace tensio
